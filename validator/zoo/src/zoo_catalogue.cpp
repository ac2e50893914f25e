// The zoo's catalogue: feasible motions by name, and the labelled list of feasible motions and fakes.
#include <functional>
#include <map>

#include "han/validator/motion_io.h"
#include "han/validator/zoo.h"
#include "zoo_body.h"
#include "zoo_feasible.h"

namespace han::validator {
namespace {

using Builder = std::function<Result<Motion>(const zoo::ZooBody&, double)>;

struct Feasible {
  std::string name;
  std::string description;
  Builder build;
};

const std::vector<Feasible>& feasible_table() {
  static const std::vector<Feasible> table = {
      {"stand", "standing still with millimetre CoM sway", zoo::build_stand},
      {"squat_slow", "squats at 0.25 Hz, 15 cm root drop",
       [](const zoo::ZooBody& b, double T) { return zoo::build_squat(b, T, 0.25, 0.15); }},
      {"squat_fast", "squats at 0.6 Hz, 10 cm root drop",
       [](const zoo::ZooBody& b, double T) { return zoo::build_squat(b, T, 0.6, 0.10); }},
      {"weight_shift", "CoM shifted ±6 cm side to side at 0.25 Hz, feet planted", zoo::build_weight_shift},
      {"wave_left", "left arm raised and waving while standing",
       [](const zoo::ZooBody& b, double T) { return zoo::build_wave(b, T, false); }},
      {"wave_both", "both arms raised and waving while standing",
       [](const zoo::ZooBody& b, double T) { return zoo::build_wave(b, T, true); }},
      {"turn_in_place", "stepping turn 90° to the left, 22.5° per pair of steps", zoo::build_turn_in_place},
      {"step_in_place", "stepping in place, 0.7 s per step, 7 cm foot clearance", zoo::build_step_in_place},
      {"walk_0.3", "forward walk at 0.3 m/s (ZMP preview control)",
       [](const zoo::ZooBody& b, double T) { return zoo::build_walk(b, T, 0.3); }},
      {"walk_0.5", "forward walk at 0.5 m/s (ZMP preview control)",
       [](const zoo::ZooBody& b, double T) { return zoo::build_walk(b, T, 0.5); }},
      {"walk_0.8", "forward walk at 0.8 m/s (ZMP preview control)",
       [](const zoo::ZooBody& b, double T) { return zoo::build_walk(b, T, 0.8); }},
  };
  return table;
}

const Feasible* find_feasible(const std::string& name) {
  for (const auto& f : feasible_table()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// The Motion invariants (SPEC §4.1) that the readers enforce hold for every zoo motion but the NaN one.
Result<Motion> checked(const Robot& robot, Result<Motion> m) {
  if (!m) return m;
  MotionLimits limits;
  limits.expected_joints = static_cast<int>(robot.profile.joints.size());
  return validate_motion(std::move(m.value()), limits);
}

ZooMotion fake(std::string name, const std::string& source, std::string description, Motion motion) {
  return ZooMotion{std::move(name), false, std::move(description), std::move(motion), source, false};
}

}  // namespace

std::vector<std::string> feasible_motion_names() {
  std::vector<std::string> names;
  for (const auto& f : feasible_table()) names.push_back(f.name);
  return names;
}

Result<Motion> make_feasible(const Robot& robot, const std::string& name, double duration_s) {
  const Feasible* f = find_feasible(name);
  if (f == nullptr) return make_error("zoo_unknown_motion", "no feasible zoo motion " + name, "name");
  auto body = zoo::make_zoo_body(robot);
  if (!body) return body.error();
  return checked(robot, f->build(*body, duration_s > 0 ? duration_s : kZooDefaultDurationS));
}

namespace {

// The fakes of SPEC §5.3, made from the feasible `stand` and `walk_0.5`.
Status add_fakes(const Robot& robot, const Motion& stand, const Motion& walk, std::vector<ZooMotion>& zoo) {
  zoo.push_back(fake("stand_floating", "stand", "root +0.3 m held for 1 s from 3 s, joints unchanged", make_floating(stand)));
  zoo.push_back(fake("stand_sliding", "stand", "root slides at 1 m/s from 2 s, feet planted in the joints", make_sliding(stand)));
  zoo.push_back(fake("stand_teleport", "stand", "root jumps 0.5 m forward in one frame at 4 s", make_teleport(stand)));
  zoo.push_back(fake("walk_0.5_teleport", "walk_0.5", "root jumps 0.5 m sideways in one frame at 4 s",
                     make_teleport(walk, 4.0, {0.0, 0.5, 0.0})));
  zoo.push_back(fake("walk_0.5_timewarp3", "walk_0.5", "walk_0.5 played 3x faster (3.3 s)", make_time_warp(walk, 3.0)));
  zoo.push_back(fake("walk_0.5_timewarp5", "walk_0.5", "walk_0.5 played 5x faster (2 s)", make_time_warp(walk, 5.0)));
  // Long sources, so that a time-warped fake is as long as a real motion and not rejected only for length.
  for (int factor : {3, 5}) {
    auto longer = make_feasible(robot, "walk_0.5", 8.0 * factor);
    if (!longer) return longer.error();
    zoo.push_back(fake("walk_0.5_timewarp" + std::to_string(factor) + "_long", "walk_0.5",
                       "a " + std::to_string(8 * factor) + " s walk at 0.5 m/s played " + std::to_string(factor) +
                           "x faster (8 s)",
                       make_time_warp(*longer, factor)));
  }
  zoo.push_back(fake("stand_ground_penetration", "stand", "root 0.15 m lower in every frame", make_ground_penetration(stand)));
  zoo.push_back(fake("walk_0.5_ground_penetration", "walk_0.5", "root 0.15 m lower in every frame",
                     make_ground_penetration(walk)));
  auto hyper = make_joint_limit_violation(robot, stand, {"left_knee_joint", "right_knee_joint"});
  if (!hyper) return hyper.error();
  zoo.push_back(fake("stand_knee_hyperextension", "stand", "both knees 0.5 rad beyond their lower limit for 2 s from 3 s",
                     std::move(hyper.value())));
  zoo.push_back(fake("stand_upside_down", "stand", "root rotated 180° about x", make_upside_down(stand)));
  return ok_status();
}

}  // namespace

Result<std::vector<ZooMotion>> make_zoo(const Robot& robot) {
  std::vector<ZooMotion> zoo;
  std::map<std::string, Motion> by_name;
  for (const auto& f : feasible_table()) {
    auto m = make_feasible(robot, f.name);
    if (!m) return m.error();
    by_name[f.name] = *m;
    zoo.push_back(ZooMotion{f.name, true, f.description, std::move(m.value()), "", false});
  }
  const Motion& stand = by_name["stand"];
  const Motion& walk = by_name["walk_0.5"];
  zoo.push_back(ZooMotion{"walk_0.5_noflags", true, "walk_0.5 without contact flags", strip_contacts(walk), "walk_0.5", false});
  zoo.push_back(ZooMotion{"stand_noflags", true, "stand without contact flags", strip_contacts(stand), "stand", false});
  const Status fakes = add_fakes(robot, stand, walk, zoo);
  if (!fakes) return fakes.error();
  for (auto& z : zoo) {
    auto valid = checked(robot, z.motion);
    if (!valid) return make_error(valid.error().code, z.name + ": " + valid.error().detail, valid.error().field);
    z.motion = std::move(valid.value());
  }
  ZooMotion nan = fake("walk_0.5_nan", "walk_0.5", "a NaN root height in frame 150 (a reader must refuse it)",
                       make_nan_frame(walk, 150, 2));
  nan.invalid_input = true;
  zoo.push_back(std::move(nan));
  return zoo;
}

}  // namespace han::validator
