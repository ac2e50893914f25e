// Quasi-static motions with both feet planted: the CoM target stays well inside the support polygon and
// the root and arm trajectories are built from C2 profiles (zoo_smooth.h).
#include <cmath>

#include "zoo_build.h"
#include "zoo_feasible.h"
#include "zoo_smooth.h"

namespace han::validator::zoo {

Result<Motion> build_stand(const ZooBody& body, double T) {
  return solve_timeline(body, T, [&](double t) {
    FrameTargets f = standing_targets(body, body.stand_height);
    f.pose.com_xy += Eigen::Vector2d(0.004 * faded_sine(t, 0.21, 0.0, T, 1.5), 0.006 * faded_sine(t, 0.17, 0.0, T, 1.5));
    f.pose.root_z += 0.002 * faded_sine(t, 0.3, 0.0, T, 1.5);
    return f;
  });
}

Result<Motion> build_squat(const ZooBody& body, double T, double freq, double depth) {
  const double period = 1.0 / freq;
  const int cycles = std::max(1, static_cast<int>(std::floor((T - 1.5) / period)));
  const double t0 = 0.5 * (T - cycles * period);
  constexpr double kLeanPerMetre = 0.25 / 0.15;  // rad of forward root pitch per metre of drop
  return solve_timeline(body, T, [=, &body](double t) {
    FrameTargets f = standing_targets(body, body.stand_height);
    const double phase = (t - t0) / period;
    const double drop = (phase > 0 && phase < cycles) ? depth * bump(phase - std::floor(phase)) : 0.0;
    f.pose.root_z -= drop;
    f.pose.root_rot = Eigen::Quaterniond(Eigen::AngleAxisd(kLeanPerMetre * drop, Eigen::Vector3d::UnitY()));
    return f;
  });
}

Result<Motion> build_weight_shift(const ZooBody& body, double T) {
  constexpr double kAmplitude = 0.06;  // m; the feet's support centres are ~0.12 m either side
  return solve_timeline(body, T, [&](double t) {
    FrameTargets f = standing_targets(body, body.stand_height);
    f.pose.com_xy.y() += kAmplitude * faded_sine(t, 0.25, 1.0, T - 1.0, 1.5);
    f.pose.root_z -= 0.01 * window(t, 1.0, T - 1.0, 1.5);
    return f;
  });
}

namespace {

struct ArmJoints {
  int shoulder_pitch, shoulder_roll, elbow;
};

Result<ArmJoints> arm(const ZooBody& body, const std::string& side) {
  auto p = require_joint(body, side + "_shoulder_pitch_joint");
  auto r = require_joint(body, side + "_shoulder_roll_joint");
  auto e = require_joint(body, side + "_elbow_joint");
  if (!p) return p.error();
  if (!r) return r.error();
  if (!e) return e.error();
  return ArmJoints{*p, *r, *e};
}

// Raise the arm sideways over 1.5 s, wave the forearm at 1.2 Hz, lower it again.
void wave_arm(std::vector<double>& q, const ArmJoints& a, double outward, double t, double T) {
  const double raised = window(t, 1.0, T - 1.0, 1.5);
  q[a.shoulder_roll] += outward * 1.1 * raised;
  q[a.shoulder_pitch] += -0.4 * raised;
  q[a.elbow] += -0.7 * raised + 0.45 * faded_sine(t, 1.2, 2.5, T - 2.5, 0.6);
}

}  // namespace

Result<Motion> build_wave(const ZooBody& body, double T, bool both) {
  auto left = arm(body, "left");
  auto right = arm(body, "right");
  if (!left) return left.error();
  if (!right) return right.error();
  return solve_timeline(body, T, [&](double t) {
    FrameTargets f = standing_targets(body, body.stand_height);
    wave_arm(f.pose.joints, *left, +1.0, t, T);
    if (both) wave_arm(f.pose.joints, *right, -1.0, t, T);
    return f;
  });
}

}  // namespace han::validator::zoo
