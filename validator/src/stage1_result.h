// Stage 1 of the physics gate (SPEC §5.1), internal: the dynamic consistency of the reference itself, no
// controller. Hard kinematic checks, contacts inferred from the reference, contact-consistent inverse
// dynamics per frame (residual base wrench, implied joint torques), and foot skate φ. The gate keeps
// what it reports in Stage1Summary (gate.h); the thresholds are public (han/validator/stage1.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "contacts.h"
#include "han/validator/motion.h"
#include "han/validator/reason.h"
#include "han/validator/robot.h"
#include "han/validator/stage1.h"

namespace han::validator {

/// One hard kinematic violation: `code` is stable, `frame` the first frame it occurred in (0-based).
struct KinematicViolation {
  std::string code;    ///< joint_limit, joint_speed, joint_acc, root_speed, root_acc, root_angular_speed,
                       ///< floor_penetration, upside_down, non_finite, torque_window
  int frame = 0;
  int count = 1;       ///< frames with this code (and joint, where there is one)
  double value = 0;    ///< the worst value over those frames (NaN for non_finite)
  double limit = 0;    ///< the limit it broke
  std::string detail;  ///< e.g. "left_knee_joint 3.05 rad > max 2.8798 + 0.02"
  std::string reason() const;  ///< "joint_limit at frame 12: left_knee_joint …"
  Reason as_reason() const;    ///< {code, value, limit, detail with the frame and count}
};

/// Per-frame series (one entry per inverse-dynamics sample) for reports.
struct Stage1Series {
  std::vector<double> time_s;
  std::vector<int> frame;               ///< the motion frame each sample reads (its contact flags; reasons name it)
  std::vector<double> root_height_m;
  std::vector<std::array<std::uint8_t, kContactGroups>> contacts;  ///< groups used by the dynamics
  std::vector<double> residual_g;       ///< ‖residual force‖ / (m·g)
  std::vector<double> residual_torque_nm;
  std::vector<double> torque_ratio;     ///< max over joints of |τ| / limit
  std::vector<double> joint_torque;     ///< samples × joints, row-major, N·m
};

struct Stage1Result {
  bool kinematic_ok = true;
  /// Every check's worst value over the motion (per code: the worst joint or body) with its limit,
  /// violated or not: what the thresholds were calibrated on.
  std::vector<Reason> checks;
  double smoothing_cutoff_hz = 0;    ///< the −3 dB frequency of the fit actually used at this fps
  std::vector<KinematicViolation> violations;  ///< first occurrence per code (and joint)
  std::vector<std::string> reasons;            ///< violations[i].reason(), same order
  double residual_g_mean = 0;        ///< mean over samples of ‖residual force‖ / (m·g)
  double residual_g_peak = 0;
  /// Max over windows of residual_window_s of the mean residual: a sustained need (a floating second)
  /// stands out, a one-frame spike of real data does not.
  double residual_g_window_peak = 0;
  double residual_torque_nm_mean = 0;
  double residual_torque_nm_peak = 0;
  std::vector<double> peak_torque_ratio;  ///< per joint: max |τ| / limit
  double peak_torque_ratio_max = 0;
  int peak_torque_joint = -1;
  /// Max over windows of residual_window_s of the mean per-sample torque_ratio: a motion too fast for
  /// the motors (time-warped) needs more than the limits for long, a noisy frame of real data does not.
  double torque_ratio_window_peak = 0;
  double foot_skate_cm_s = 0;        ///< φ: mean horizontal sole speed over static-contact foot-frames
  double contact_fraction = 0;       ///< fraction of samples with at least one support point (foot or body)
  double body_support_fraction = 0;  ///< fraction of samples where a non-foot body supported the robot
  bool contacts_from_flags = false;
  Stage1Series series;
};

/// Runs stage 1. `motion` must be valid (a reader or validate_motion built it) with the robot's joint
/// count. Fails with `stage1_joint_count` or `robot_profile_invalid` (no usable foot sites); a motion
/// that breaks the checks is a Stage1Result with violations, not an error. `scratch`, when given, is an
/// mjData of robot.model used for the kinematics and left in an arbitrary state (a gate run passes one
/// scratch to every stage: making an mjData is a large allocation); otherwise stage 1 makes its own.
Result<Stage1Result> run_stage1(const Robot& robot, const Motion& motion, const Stage1Config& config = {},
                                mjData* scratch = nullptr);

}  // namespace han::validator
