// Why the gate held a motion back: one stable code per rule, with the measured value and the limit it
// broke, so callers (the HTTP answer, `hanctl eval`'s reason counts, tests) branch on the code, not on text.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace han::validator {

struct Reason {
  /// Stable: joint_limit, joint_speed, joint_acc, root_speed, root_acc, root_angular_speed,
  /// root_jump, floor_penetration, upside_down, non_finite, torque_window (stage 1, kinematic); residual_g_mean,
  /// residual_g_window_peak,
  /// foot_skate_cm_s, tracked_s (reject rules); not_survived, fall; b_mpjpe_mm, b_foot_skate_cm_s,
  /// b_assist_g_mean, a_mpjpe_mm, a_foot_skate_cm_s, a_assist_g_mean (what keeps a survivor out of B / A).
  std::string code;
  double value = 0;    ///< the measured number (NaN when the metric itself was not finite)
  double limit = 0;    ///< the configured limit it was compared with
  std::string detail;  ///< for people: where and how ("left_knee_joint at frame 12, 3 frames")
  /// "code value > limit: detail" (or "code: detail" when value and limit say nothing).
  std::string text() const;
};

/// {"code", "value", "limit", "detail"}; a non-finite value is written as null.
void to_json(nlohmann::json& j, const Reason& r);

/// True when `value` breaks an upper `limit`: above it, or not a number (NaN must never pass a check).
inline bool exceeds(double value, double limit) { return !(value <= limit); }

}  // namespace han::validator
