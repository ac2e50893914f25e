// The fake transforms by name, with the zoo's default parameters: one list for `hanctl fake` and
// `hanctl eval --fakes`.
#include "han/validator/zoo.h"

namespace han::validator {

const std::vector<std::string>& fake_kind_names() {
  static const std::vector<std::string> kinds = {"floating",  "sliding",   "teleport",
                                                 "timewarp3", "timewarp5", "ground_penetration",
                                                 "knee_hyperextension", "upside_down", "nan"};
  return kinds;
}

Result<Motion> make_fake(const Robot& robot, const std::string& kind, const Motion& m) {
  if (kind == "floating") return make_floating(m);
  if (kind == "sliding") return make_sliding(m);
  if (kind == "teleport") return make_teleport(m);
  if (kind == "timewarp3") return make_time_warp(m, 3.0);
  if (kind == "timewarp5") return make_time_warp(m, 5.0);
  if (kind == "ground_penetration") return make_ground_penetration(m);
  if (kind == "upside_down") return make_upside_down(m);
  if (kind == "nan") return make_nan_frame(m, static_cast<int>(m.frames.size() / 2));
  if (kind == "knee_hyperextension") return make_joint_limit_violation(robot, m, {"left_knee_joint", "right_knee_joint"});
  return make_error("zoo_unknown_fake", "unknown fake " + kind, "kind");
}

}  // namespace han::validator
