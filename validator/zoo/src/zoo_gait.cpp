#include "zoo_gait.h"

#include <cmath>

#include "zoo_smooth.h"

namespace han::validator::zoo {
namespace {

// The swing foot moves in the plane only while it is clear of the floor (after the first 5 % of the swing; it is then a few tenths of a millimetre up).
constexpr double kPlanarStart = 0.05;
constexpr double kPlanarSpan = 0.90;
// The heel rises over the second half of the double support (the ZMP is then ahead of the trailing
// foot's toes); the swing keeps the foot pitched while it trails and brings it flat before landing.
constexpr double kHeelRiseStart = 0.5;
constexpr double kFlattenStart = 0.3;
constexpr double kFlattenSpan = 0.6;
constexpr double kTrailingM = 0.05;  // a swing foot this far behind the stance foot toes off

FootPlacement blend(const FootPlacement& a, const FootPlacement& b, double s) {
  return {a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s, a.yaw + (b.yaw - a.yaw) * s};
}

}  // namespace

GaitPlan::GaitPlan(const ZooBody& body, std::array<FootPlacement, 2> start, double start_s, GaitTiming timing)
    : body_(body), timing_(timing), feet_(start) {
  zmp_ = centre();
  add(start_s, -1, {}, zmp_);
}

Eigen::Vector2d GaitPlan::centre() const {
  return 0.5 * (body_.support_centre(0, feet_[0]) + body_.support_centre(1, feet_[1]));
}

GaitPlan::Phase& GaitPlan::add(double duration, int swing, const FootPlacement& swing_to,
                               const Eigen::Vector2d& zmp_to) {
  Phase p;
  p.t0 = end();
  p.t1 = p.t0 + duration;
  p.swing = swing;
  p.from = feet_;
  if (swing >= 0) feet_[swing] = swing_to;
  p.to = feet_;
  p.zmp_from = zmp_;
  p.zmp_to = zmp_to;
  zmp_ = zmp_to;
  phases_.push_back(p);
  return phases_.back();
}

void GaitPlan::step(int foot, const FootPlacement& to) {
  const int stance = 1 - foot;
  const Eigen::Vector2d support = body_.support_centre(stance, feet_[stance]);
  const Eigen::Vector2d behind = body_.support_centre(foot, feet_[foot]) - support;
  const Eigen::Vector2d heading(std::cos(feet_[stance].yaw), std::sin(feet_[stance].yaw));
  const bool trailing = steps_ > 0 && behind.dot(heading) < -kTrailingM;
  const double pitch = trailing ? timing_.toe_off_rad : 0.0;
  Phase& shift = add(steps_ == 0 ? timing_.first_shift_s : timing_.double_s, -1, {}, support);
  if (pitch > 0) shift.toe_off = foot;
  add(timing_.single_s, foot, to, support).swing_pitch = pitch;
  ++steps_;
}

void GaitPlan::finish(double end_s) {
  add(timing_.last_shift_s, -1, {}, centre());
  if (end_s > end()) add(end_s - end(), -1, {}, zmp_);
}

GaitSample GaitPlan::at(double t) const {
  std::size_t i = 0;
  while (i + 1 < phases_.size() && t >= phases_[i].t1) ++i;
  const Phase& p = phases_[i];
  const double s = std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0);
  GaitSample out;
  out.feet = p.from;
  if (p.swing < 0) {
    out.zmp = p.zmp_from + (p.zmp_to - p.zmp_from) * min_jerk(s);
    if (p.toe_off >= 0) {
      out.pitch[p.toe_off] = timing_.toe_off_rad * min_jerk((s - kHeelRiseStart) / (1.0 - kHeelRiseStart));
      out.heel[p.toe_off] = !(s > kHeelRiseStart);
    }
    return out;
  }
  out.zmp = p.zmp_to;
  out.feet[p.swing] = blend(p.from[p.swing], p.to[p.swing], min_jerk((s - kPlanarStart) / kPlanarSpan));
  out.lift[p.swing] = timing_.clearance_m * bump(s);
  out.pitch[p.swing] = p.swing_pitch * (1.0 - min_jerk((s - kFlattenStart) / kFlattenSpan));
  out.heel[p.swing] = false;
  out.toe[p.swing] = false;
  return out;
}

}  // namespace han::validator::zoo
