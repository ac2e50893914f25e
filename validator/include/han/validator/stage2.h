// Stage 2 of the gate (SPEC §5.1), its criterion and results: forward simulation of the robot tracking the
// reference under a TrackingController, the fall criterion, and the execution metrics. The simulation
// itself, and the record of what it applied to MuJoCo (bench_validator's baseline), are internal
// (validator/src/stage2_run.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"

namespace han::validator {

/// The fall criterion (SPEC §5.1); all deviations are world-frame, from the reference at the same time.
struct FallCriterion {
  double max_height_dev_m = 0.25;   ///< |root z − reference root z|
  double max_orient_dev_rad = 1.0;  ///< angle of q_ref⁻¹·q
  double max_horiz_dev_m = 0.5;     ///< horizontal root drift (a teleport therefore fails)
};

Result<FallCriterion> fall_criterion_from_json(const nlohmann::json& j, const std::string& field = "fall");
nlohmann::json to_json(const FallCriterion& c);

/// One row per evaluated frame (the motion's frame rate).
struct Stage2Frame {
  double t = 0;
  double mpjpe_mm = 0;         ///< root-relative, mean over tracked bodies
  double world_mpjpe_mm = 0;
  double root_height_m = 0, ref_root_height_m = 0;
  double height_dev_m = 0, orient_dev_rad = 0, horiz_dev_m = 0;
  std::array<std::uint8_t, 2> sim_contact{};   ///< left, right foot touching the floor in simulation
  double assist_force_g = 0;   ///< ‖assist force‖ / (m·g) at this frame
  double assist_torque_g = 0;  ///< ‖assist torque‖ / (m·g·arm)
  double max_torque_ratio = 0; ///< max over joints of |τ| / limit, τ the torque the joint received
};

struct Stage2Result {
  bool survived = false;
  double tracked_s = 0;             ///< d: time until the fall (or the whole duration)
  double duration_s = 0;
  std::string fall_reason;          ///< empty when survived: height, orientation, drift, unstable:<warning>
  double mpjpe_mm = 0;              ///< μ, over tracked frames
  double world_mpjpe_mm = 0;
  double e_vel_mm = 0;              ///< mm/frame
  double e_acc_mm = 0;              ///< mm/frame²
  double sim_foot_skate_cm_s = 0;   ///< simulated feet, during reference static contact
  std::vector<double> peak_torque_ratio;  ///< per profile joint: max |received torque| / limit
  /// Received torque over the limit, per step the worst joint's max(0, |τ|/limit − 1): its max, its mean
  /// over steps, and the fraction of steps where it exceeds 5 %.
  double torque_excess_worst = 0, torque_excess_mean = 0, torque_excess_steps_over_5pct = 0;
  double assist_g_mean = 0, assist_g_peak = 0;  ///< fraction of m·g, over simulated steps
  double sim_seconds = 0;
  std::vector<Stage2Frame> frames;
  std::vector<std::vector<double>> frame_torques;  ///< per frame, per profile joint: received torque (N·m)
};

}  // namespace han::validator
