// A robot-joint-space motion (SPEC §4.1). Built only by the readers in motion_io.h, which check it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace han::validator {

/// One frame: root position (m, world, z up), root orientation quaternion w,x,y,z (unit), joint
/// positions (rad, in the robot profile's order) and optionally the four foot-contact flags
/// [left heel, left toe, right heel, right toe].
struct MotionFrame {
  std::array<double, 3> root_pos{};
  std::array<double, 4> root_quat_wxyz{1, 0, 0, 0};
  std::vector<double> joints;
  std::optional<std::array<std::uint8_t, 4>> contacts;
};

/// A trajectory at a fixed frame rate. Invariants (enforced by the readers): fps in [10, 240], at least
/// two frames, every frame has the same joint count and contact-flag presence, all numbers finite,
/// quaternions unit within 1e-3 (renormalised).
struct Motion {
  double fps = 30.0;
  int joint_count = 0;
  std::vector<MotionFrame> frames;

  double duration_s() const { return frames.empty() ? 0.0 : static_cast<double>(frames.size() - 1) / fps; }
  bool has_contacts() const { return !frames.empty() && frames.front().contacts.has_value(); }
};

}  // namespace han::validator
