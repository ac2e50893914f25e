// Motion invariants (SPEC §2 step 1), shared by every reader and by generators.
#include <cmath>
#include <string>

#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

std::string frame_field(std::size_t i, const char* part) {
  return "frames[" + std::to_string(i) + "]." + part;
}

Status check_finite(const MotionFrame& f, std::size_t i) {
  for (std::size_t k = 0; k < 3; ++k)
    if (!std::isfinite(f.root_pos[k]))
      return make_error("motion_non_finite", "root position is not finite",
                        frame_field(i, "root_pos[") + std::to_string(k) + "]");
  for (std::size_t k = 0; k < 4; ++k)
    if (!std::isfinite(f.root_quat_wxyz[k]))
      return make_error("motion_non_finite", "root quaternion is not finite",
                        frame_field(i, "root_quat_wxyz[") + std::to_string(k) + "]");
  for (std::size_t k = 0; k < f.joints.size(); ++k)
    if (!std::isfinite(f.joints[k]))
      return make_error("motion_non_finite", "joint position is not finite",
                        frame_field(i, "joints[") + std::to_string(k) + "]");
  return ok_status();
}

// Renormalises only when the norm is measurably off, so that a normalised quaternion keeps its bits
// and validation is idempotent (the episodeHash of a written and re-read motion does not change). The
// bound is 1e-14, not a few ulps: dividing by the computed norm leaves ‖q‖² up to ~1.6e-15 from 1 (fuzz
// finding: 4.4e-16 after one pass, renormalised again on re-reading, so the hash changed).
Status normalise_quat(std::array<double, 4>& q, double tolerance, std::size_t i) {
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const double n = std::sqrt(n2);
  if (!(n > 0) || std::abs(n - 1.0) > tolerance)
    return make_error("motion_bad_quaternion",
                      "root quaternion norm " + std::to_string(n) + " is not 1 within tolerance",
                      frame_field(i, "root_quat_wxyz"));
  if (std::abs(n2 - 1.0) > 1e-14)
    for (double& c : q) c /= n;
  return ok_status();
}

Status check_frame(MotionFrame& f, std::size_t i, std::size_t joints, bool contacts,
                   const MotionLimits& limits) {
  if (f.joints.size() != joints)
    return make_error("motion_joint_count",
                      "frame has " + std::to_string(f.joints.size()) + " joints, expected " +
                          std::to_string(joints),
                      frame_field(i, "joints"));
  if (f.contacts.has_value() != contacts)
    return make_error("motion_bad_contact_flag", "contact flags must be given in every frame or none",
                      frame_field(i, "contacts"));
  if (f.contacts)
    for (std::size_t k = 0; k < 4; ++k)
      if ((*f.contacts)[k] > 1)
        return make_error("motion_bad_contact_flag", "a contact flag must be 0 or 1",
                          frame_field(i, "contacts[") + std::to_string(k) + "]");
  if (auto s = check_finite(f, i); !s) return s;
  return normalise_quat(f.root_quat_wxyz, limits.quat_tolerance, i);
}

}  // namespace

Result<Motion> validate_motion(Motion motion, const MotionLimits& limits) {
  if (!std::isfinite(motion.fps) || motion.fps < limits.min_fps || motion.fps > limits.max_fps)
    return make_error("motion_bad_fps",
                      "fps " + std::to_string(motion.fps) + " outside [" + std::to_string(limits.min_fps) +
                          ", " + std::to_string(limits.max_fps) + "]",
                      "fps");
  const int min_frames = limits.min_frames < 2 ? 2 : limits.min_frames;
  if (motion.frames.size() < static_cast<std::size_t>(min_frames))
    return make_error("motion_too_few_frames",
                      std::to_string(motion.frames.size()) + " frames, need at least " +
                          std::to_string(min_frames),
                      "frames");
  const double duration = static_cast<double>(motion.frames.size() - 1) / motion.fps;
  if (duration > limits.max_duration_s)
    return make_error("motion_too_long",
                      "duration " + std::to_string(duration) + " s above the maximum " +
                          std::to_string(limits.max_duration_s) + " s",
                      "frames");
  const std::size_t joints = limits.expected_joints > 0 ? static_cast<std::size_t>(limits.expected_joints)
                                                        : motion.frames.front().joints.size();
  const bool contacts = motion.frames.front().contacts.has_value();
  for (std::size_t i = 0; i < motion.frames.size(); ++i)
    if (auto s = check_frame(motion.frames[i], i, joints, contacts, limits); !s) return s.error();
  motion.joint_count = static_cast<int>(joints);
  return motion;
}

}  // namespace han::validator
