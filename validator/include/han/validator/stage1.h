// Stage 1 of the physics gate (SPEC §5.1): the dynamic consistency of the reference itself, no
// controller. Hard kinematic checks, contacts inferred from the reference, contact-consistent inverse
// dynamics per frame (residual base wrench, implied joint torques), and foot skate φ.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "han/validator/contact_dynamics.h"
#include "han/validator/contacts.h"
#include "han/validator/motion.h"
#include "han/validator/reason.h"
#include "han/validator/robot.h"

namespace han::validator {

/// Thresholds, with the defaults the gate uses unless config/ says otherwise. Speeds and accelerations
/// of the kinematic checks are finite differences of the raw frames (forward for speed, central second
/// difference for acceleration), so a one-frame teleport shows at any fps.
struct Stage1Config {
  // Hard kinematic checks.
  double joint_limit_tolerance_rad = 0.05;   ///< beyond the MJCF range by more than this: violation (≈3°:
                                             ///< retargeting rounds at the limits; a fake goes well past)
  double max_joint_speed_rad_s = 30.0;       ///< G1 motors top out near 20–30 rad/s
  double max_joint_acc_rad_s2 = 1500.0;      ///< mocap noise at 30 fps stays far below
  double max_root_speed_m_s = 8.0;           ///< above a retargeted sprint; a 0.5 m one-frame jump at 30 fps is 15
  double max_root_acc_m_s2 = 80.0;           ///< ~8 g (jump landings stay below ~5 g); that teleport is 450 m/s²
  double max_root_angular_speed_rad_s = 25.0;
  double floor_penetration_tolerance_m = 0.05;  ///< retargeted feet dip 1–4 cm (SPEC §5.1)
  double max_root_tilt_deg = 120.0;          ///< root z-axis further than this from world up: upside-down
                                             ///< (lying on the floor, 90°, stays allowed)
  // Contacts inferred when the motion has no flags: a group (heel/toe of a foot) is in contact when its
  // lowest sole is below contact_height_on_m and its horizontal speed below contact_speed_on_m_s; it
  // leaves contact above contact_height_off_m or contact_speed_off_m_s (hysteresis).
  double contact_height_on_m = 0.035;
  double contact_height_off_m = 0.05;
  double contact_speed_on_m_s = 0.8;
  double contact_speed_off_m_s = 1.2;
  /// A flagged group counts for the dynamics only while its lowest sole is below this: flags that claim
  /// contact for a foot in the air (a floating fake keeps its flags) do not hold the robot up.
  double contact_flag_max_height_m = 0.06;
  // Foot skate φ: a foot is in static contact in a frame when both its heel and toe groups are — by the
  // flags, or by height alone (same hysteresis, speed ignored: a planted foot that slides must count),
  // and, without flags, low through ±static_contact_margin_s around the frame (an erosion of the
  // low-height mask): the frames where a swing foot skims the floor just after lift-off or before
  // touch-down drop out, a foot that slides along the floor for longer does not.
  double static_contact_margin_s = 0.1;
  /// Bodies other than the feet may support the robot where a collision geom's lowest point is below
  /// this (kneeling, sitting, lying, hands on the floor: fall-and-get-up references). ≤ 0 disables.
  double body_support_height_m = 0.03;
  // Inverse dynamics.
  ContactDynamicsConfig dynamics;
  double id_rate_hz = 0;                     ///< 0: the motion's own frames; else resampled at this rate
  /// Accelerations are averaged over a centred window of about this length (2·floor(½·s·rate)+1 samples,
  /// 3 at 30 fps) before the dynamics (0: off):
  /// finite differences of mocap amplify its jitter (2 mm white noise at 30 fps is ~1 g), and the
  /// friction cone cannot absorb the downward half of it. Off by default: on the zoo even 3 samples at
  /// 30 fps halve the residual of the ×3 time warp (0.51 → 0.30 m·g mean) and its windowed torque ratio
  /// (1.41 → 0.89), and SPEC §5.2 measured 0.08 m·g on real windows without smoothing.
  double acc_smoothing_s = 0;
  int max_violations_listed = 32;            ///< reasons kept (the count is always exact)
  double residual_window_s = 1.0;            ///< window of Stage1Result::residual_g_window_peak
};

/// One hard kinematic violation: `code` is stable, `frame` the first frame it occurred in (0-based).
struct KinematicViolation {
  std::string code;    ///< joint_limit, joint_speed, joint_acc, root_speed, root_acc, root_angular_speed,
                       ///< floor_penetration, upside_down, non_finite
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
  std::vector<double> root_height_m;
  std::vector<std::array<std::uint8_t, kContactGroups>> contacts;  ///< groups used by the dynamics
  std::vector<double> residual_g;       ///< ‖residual force‖ / (m·g)
  std::vector<double> residual_torque_nm;
  std::vector<double> torque_ratio;     ///< max over joints of |τ| / limit
  std::vector<double> joint_torque;     ///< samples × joints, row-major, N·m
};

struct Stage1Result {
  bool kinematic_ok = true;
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
/// that breaks the checks is a Stage1Result with violations, not an error.
Result<Stage1Result> run_stage1(const Robot& robot, const Motion& motion, const Stage1Config& config = {});

}  // namespace han::validator
