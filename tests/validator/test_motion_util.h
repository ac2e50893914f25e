// Shared helpers for the motion / stage-1 tests: small synthetic motions and the robot under test.
#pragma once

#include <cmath>
#include <string>

#include "han/validator/motion.h"
#include "han/validator/robot.h"

namespace han::validator::testing {

/// A smooth synthetic motion with `joints` joints: every number depends on frame and column, so any
/// two cells differ.
inline Motion synthetic_motion(int frames, int joints = 29, double fps = 30, bool contacts = false) {
  Motion m;
  m.fps = fps;
  m.joint_count = joints;
  for (int i = 0; i < frames; ++i) {
    MotionFrame f;
    const double t = i / fps;
    f.root_pos = {0.1 * t, 0.01 * std::sin(t), 0.78 + 0.01 * std::cos(2 * t)};
    const double yaw = 0.2 * t;
    f.root_quat_wxyz = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    for (int j = 0; j < joints; ++j) f.joints.push_back(0.1 * std::sin(t + 0.3 * j));
    if (contacts) f.contacts = std::array<std::uint8_t, 4>{1, static_cast<std::uint8_t>(i % 2), 0, 1};
    m.frames.push_back(f);
  }
  return m;
}

/// The project's G1 (robots/unitree_g1).
inline Robot project_g1() {
  auto r = load_robot(HAN_ROBOTS_DIR, "unitree_g1");
  if (!r) throw std::runtime_error(r.error().code + ": " + r.error().detail + " " + r.error().field);
  return std::move(r).value();
}

}  // namespace han::validator::testing
