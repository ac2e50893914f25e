// The built-in tracker: residual force control (Yuan & Kitani 2020). Joint PD toward the reference with
// gains proportional to each joint's torque limit and critical damping against each dof's own inertia,
// the damping integrated implicitly by MuJoCo; contact-consistent feedforward torques; the torque each
// joint receives kept within its limit. Plus a root wrench toward the reference, recomputed every step,
// bounded by B·m·g (B = 0 is pure physics). No learned weights. docs/validator.md has the measurements
// behind the defaults.
#pragma once

#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"
#include "han/validator/controller.h"
#include "han/validator/robot.h"

namespace han::validator {

struct TrackerConfig {
  double kp_per_limit = 4.0;       ///< joint stiffness, N·m/rad per N·m of torque limit
  double damping_ratio = 1.0;      ///< joint damping relative to critical (using each dof's inertia)
  double feedforward_gain = 1.0;   ///< scale on the contact-consistent feedforward torques (0 = none)
  double pd_rate_hz = 500;         ///< joint PD rate (= physics rate; timestep 1/pd_rate_hz)
  double outer_rate_hz = 500;      ///< assist wrench updated at this rate (held between updates)
  double assist_budget = 0.5;      ///< B: ‖assist force‖ ≤ B·m·g
  double assist_torque_arm_m = 0.5;  ///< ‖assist torque‖ ≤ B·m·g·arm
  double com_kp = 25;              ///< assist force = m·(kp·Δc + kd·Δċ) + residual, 1/s² (ω = 5 rad/s)
  double com_kd = 10;              ///< 1/s (2ω: critical)
  double rot_kp = 400;             ///< assist torque = I·(kp·Δθ + kd·Δω̄) + residual, 1/s² (ω = 20 rad/s)
  double rot_kd = 40;              ///< 1/s
  /// Scale on the reference's own residual base wrench (what its contacts cannot explain), fed forward.
  double residual_feedforward_gain = 1.0;
  /// Balance layer: this fraction of the assist's PD wrench is also produced through the legs (joint
  /// torques −Jᵀ·w at the feet touching the floor), not by a force on the base. 0 = off.
  double balance_gain = 2;
  /// The assist's targets (reference CoM, its velocity, ω̄, residual wrench) are averaged over ± this
  /// many seconds: single-frame capture jitter in them would otherwise drive the assist. 0 = none.
  /// 0.1 s with the 1-cm dead band: docs/validator.md (G1 Moves assist).
  double reference_smoothing_s = 0.1;
  /// The reference's contact-consistent inverse dynamics (its feedforward torques, residual wrench and
  /// centroidal targets) and its grounding (the vertical shift that puts a planted sole on the floor) are
  /// solved at every this-many control samples, the last one and both sides of every reference contact
  /// change, and linear in between; 1 = every sample. 5 (10 ms at 500 Hz): the
  /// solve was the gate's main cost outside mj_step, and the accelerations it reads are averaged over
  /// ±reference_smoothing_s anyway (docs/validator.md, Speed; 10 was measured and not taken: 3 more falls
  /// on the long real clips for 2 % of speed). Part of the validatorId.
  int reference_dynamics_stride = 5;
  /// No PD assist while the CoM is within this distance of the reference's (and the root within
  /// assist_deadband_rad of its orientation); beyond, the error minus the band drives the PD. 0 = none.
  double assist_deadband_m = 0.01;  ///< 1 cm: CoM errors at the capture's noise level get no PD force
  double assist_deadband_rad = 0;
};

/// Reads a TrackerConfig from JSON; every field optional, unknown fields are an error.
Result<TrackerConfig> tracker_config_from_json(const nlohmann::json& j, const std::string& field = "tracker");
nlohmann::json to_json(const TrackerConfig& c);

/// Creates the built-in tracker for `robot` (which must outlive it).
std::unique_ptr<TrackingController> make_residual_force_tracker(const Robot& robot, const TrackerConfig& c);

/// The gate's default factory: the built-in tracker with `c`, its budget replaced by the run's.
std::shared_ptr<const ControllerFactory> residual_force_tracker_factory(const TrackerConfig& c);

}  // namespace han::validator
