// The built-in tracker: residual force control (Yuan & Kitani 2020). Joint PD toward the reference
// (gains proportional to each joint's torque limit, stable-PD damping), contact-consistent feedforward,
// torques clipped to the limits, plus a root wrench toward the reference bounded by B·m·g (B = 0 is pure
// physics). No learned weights.
#pragma once

#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"
#include "han/validator/controller.h"
#include "han/validator/robot.h"

namespace han::validator {

struct TrackerConfig {
  double kp_per_limit = 8.0;       ///< joint stiffness, N·m/rad per N·m of torque limit
  double damping_ratio = 0.3;      ///< joint damping relative to critical (using each dof's inertia)
  double feedforward_gain = 1.0;   ///< scale on the contact-consistent feedforward torques (0 = none)
  double pd_rate_hz = 500;         ///< joint PD rate (= physics rate; timestep 1/pd_rate_hz)
  double outer_rate_hz = 50;       ///< assist wrench updated at this rate (held between updates)
  double assist_budget = 0.5;      ///< B: ‖assist force‖ ≤ B·m·g
  double assist_torque_arm_m = 0.5;  ///< ‖assist torque‖ ≤ B·m·g·arm
  double com_kp = 100;             ///< assist force = m·(kp·Δc + kd·Δċ), 1/s²
  double com_kd = 20;              ///< 1/s
  double rot_kp = 100;             ///< assist torque = I·(kp·Δθ + kd·Δω), 1/s², whole-body inertia I
  double rot_kd = 20;              ///< 1/s
  /// No assist while the CoM is within this distance of the reference's and the root within
  /// assist_deadband_rad of its orientation (beyond: the error minus the band drives the PD). Real
  /// references float and tilt their stance feet by this much; the assist must not hold the robot to them.
  double assist_deadband_m = 0.01;
  double assist_deadband_rad = 0.02;
};

/// Reads a TrackerConfig from JSON; every field optional, unknown fields are an error.
Result<TrackerConfig> tracker_config_from_json(const nlohmann::json& j, const std::string& field = "tracker");
nlohmann::json to_json(const TrackerConfig& c);

/// Creates the built-in tracker for `robot`.
std::unique_ptr<TrackingController> make_residual_force_tracker(const Robot& robot, const TrackerConfig& c);

}  // namespace han::validator
