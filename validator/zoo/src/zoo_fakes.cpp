// Fake transforms (SPEC §5.3): each changes one physical aspect of a motion and nothing else.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <mujoco/mujoco.h>

#include "han/validator/zoo.h"
#include "zoo_smooth.h"

namespace han::validator {
namespace {

double frame_time(const Motion& m, std::size_t i) { return static_cast<double>(i) / m.fps; }

Eigen::Quaterniond quat(const MotionFrame& f) {
  return {f.root_quat_wxyz[0], f.root_quat_wxyz[1], f.root_quat_wxyz[2], f.root_quat_wxyz[3]};
}

void set_quat(MotionFrame& f, const Eigen::Quaterniond& q) { f.root_quat_wxyz = {q.w(), q.x(), q.y(), q.z()}; }

// Start time moved earlier if needed so that a change lasting `span_s` ends inside the motion.
double fit_start(const Motion& m, double start_s, double span_s) {
  return std::clamp(start_s, 0.0, std::max(0.0, m.duration_s() - span_s));
}

MotionFrame interpolate(const MotionFrame& a, const MotionFrame& b, double s) {
  MotionFrame f = s < 0.5 ? a : b;  // contact flags from the nearest frame
  for (int k = 0; k < 3; ++k) f.root_pos[k] = a.root_pos[k] + (b.root_pos[k] - a.root_pos[k]) * s;
  for (std::size_t j = 0; j < f.joints.size(); ++j) f.joints[j] = a.joints[j] + (b.joints[j] - a.joints[j]) * s;
  set_quat(f, quat(a).slerp(s, quat(b)).normalized());
  return f;
}

}  // namespace

Motion make_floating(const Motion& m, double start_s, double hold_s, double lift_m) {
  constexpr double kRamp = 0.25;
  const double t0 = fit_start(m, start_s, hold_s + 2 * kRamp);
  const double t1 = t0 + hold_s + 2 * kRamp;
  Motion out = m;
  for (std::size_t i = 0; i < out.frames.size(); ++i) {
    out.frames[i].root_pos[2] += lift_m * zoo::window(frame_time(m, i), t0, t1, kRamp);
  }
  return out;
}

Motion make_sliding(const Motion& m, double start_s, double speed_mps) {
  constexpr double kRamp = 0.3;
  const double t0 = std::clamp(start_s, 0.0, 0.25 * m.duration_s());
  Motion out = m;
  for (std::size_t i = 0; i < out.frames.size(); ++i) {
    const double t = frame_time(m, i) - t0;
    const double s = std::clamp(t / kRamp, 0.0, 1.0);
    // Distance under a minimum-jerk velocity ramp: the ramp's integral, then constant speed.
    const double ramp_part = kRamp * s * s * s * s * (2.5 + s * (-3.0 + s));
    const double distance = t <= kRamp ? ramp_part : kRamp * 0.5 + (t - kRamp);
    out.frames[i].root_pos[0] += t > 0 ? speed_mps * distance : 0.0;
  }
  return out;
}

Motion make_teleport(const Motion& m, double at_s, std::array<double, 3> jump_m) {
  Motion out = m;
  if (out.frames.size() < 2) return out;
  const auto k = static_cast<std::size_t>(std::clamp<long>(std::lround(at_s * m.fps), 1, static_cast<long>(m.frames.size()) - 1));
  for (std::size_t i = k; i < out.frames.size(); ++i) {
    for (int c = 0; c < 3; ++c) out.frames[i].root_pos[c] += jump_m[c];
  }
  return out;
}

Motion make_time_warp(const Motion& m, double factor) {
  Motion out = m;
  if (m.frames.size() < 2 || !(factor > 0)) return out;
  const double last = static_cast<double>(m.frames.size() - 1);
  const auto n = static_cast<std::size_t>(std::floor(last / factor)) + 1;
  out.frames.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::min(static_cast<double>(i) * factor, last);
    const auto k = static_cast<std::size_t>(std::floor(s));
    const std::size_t k1 = std::min(k + 1, m.frames.size() - 1);
    out.frames.push_back(interpolate(m.frames[k], m.frames[k1], s - static_cast<double>(k)));
  }
  return out;
}

Motion make_ground_penetration(const Motion& m, double depth_m) {
  Motion out = m;
  for (auto& f : out.frames) f.root_pos[2] -= depth_m;
  return out;
}

Result<Motion> make_joint_limit_violation(const Robot& robot, const Motion& m, const std::vector<std::string>& joints,
                                          double excess_rad, double start_s, double hold_s) {
  constexpr double kRamp = 0.3;
  const double t0 = fit_start(m, start_s, hold_s + 2 * kRamp);
  const double t1 = t0 + hold_s + 2 * kRamp;
  Motion out = m;
  for (const auto& name : joints) {
    const auto& names = robot.profile.joints;
    const auto it = std::find(names.begin(), names.end(), name);
    const int jid = mj_name2id(robot.model.get(), mjOBJ_JOINT, name.c_str());
    if (it == names.end() || jid < 0) return make_error("zoo_robot_unsupported", "unknown joint " + name, "joints");
    const auto j = static_cast<std::size_t>(it - names.begin());
    const double target = robot.model->jnt_range[2 * jid] - excess_rad;
    for (std::size_t i = 0; i < out.frames.size(); ++i) {
      double& q = out.frames[i].joints[j];
      q += (target - q) * zoo::window(frame_time(m, i), t0, t1, kRamp);
    }
  }
  return out;
}

Motion make_upside_down(const Motion& m) {
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(zoo::kPi, Eigen::Vector3d::UnitX()));
  Motion out = m;
  for (auto& f : out.frames) set_quat(f, (flip * quat(f)).normalized());
  return out;
}

Motion make_nan_frame(const Motion& m, int frame, int column) {
  Motion out = m;
  if (out.frames.empty()) return out;
  MotionFrame& f = out.frames[static_cast<std::size_t>(std::clamp<int>(frame, 0, static_cast<int>(out.frames.size()) - 1))];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr std::array<int, 4> kXyzwToWxyz{1, 2, 3, 0};
  if (column < 3) {
    f.root_pos[static_cast<std::size_t>(std::max(column, 0))] = nan;
  } else if (column < 7) {
    f.root_quat_wxyz[static_cast<std::size_t>(kXyzwToWxyz[static_cast<std::size_t>(column - 3)])] = nan;
  } else if (!f.joints.empty()) {
    f.joints[std::min(static_cast<std::size_t>(column - 7), f.joints.size() - 1)] = nan;
  }
  return out;
}

Motion strip_contacts(const Motion& m) {
  Motion out = m;
  for (auto& f : out.frames) f.contacts.reset();
  return out;
}

}  // namespace han::validator
