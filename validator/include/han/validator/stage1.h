// Stage 1 of the physics gate (SPEC §5.1), its thresholds: the dynamic consistency of the reference itself,
// no controller. Hard kinematic checks, contacts inferred from the reference, contact-consistent inverse
// dynamics per frame (residual base wrench, implied joint torques), and foot skate φ. The stage itself is
// internal (validator/src/stage1_result.h).
#pragma once

namespace han::validator {

/// The contact-consistent inverse dynamics' fit (validator/src/contact_dynamics.h).
struct ContactDynamicsConfig {
  double friction = 0.6;          ///< μ of the pyramid (the G1 feet's MJCF friction)
  int pyramid_edges = 4;          ///< E ≥ 3
  double torque_length_m = 1.0;   ///< torque rows weighted by 1/this in the fit
  double regularization = 1e-8;   ///< λ, relative to the fit's scale (squared rows of A)
};

/// Thresholds, with the defaults the gate uses unless config/ says otherwise (docs/validator.md shows
/// the distributions on real captures and fakes they were set from). Speeds and accelerations come from
/// a smoothing fit of the frames (a Savitzky–Golay quadratic with a stated −3 dB cutoff), not from raw
/// finite differences; a peak rule breaks only when its value stays beyond the limit for
/// min_violation_s; a teleport is a raw root position far from that fit.
struct Stage1Config {
  // The smoothing fit and the persistence every peak rule needs.
  double smoothing_cutoff_hz = 8.0;          ///< −3 dB cutoff of the fit (≤ 0: 3-sample central differences)
  double min_violation_s = 0.05;             ///< a peak rule breaks only when held this long (≥ 1 frame)
  // Hard kinematic checks.
  double joint_limit_tolerance_rad = 0.05;   ///< beyond the MJCF range by more than this: violation (≈3°:
                                             ///< retargeting rounds at the limits; a fake goes well past)
  double max_joint_speed_rad_s = 30.0;       ///< G1 motors top out near 20–30 rad/s
  double max_joint_acc_rad_s2 = 1500.0;      ///< mocap noise at 30 fps stays far below
  double max_root_speed_m_s = 8.0;           ///< above a retargeted sprint; a 0.5 m one-frame jump at 30 fps is 15
  double max_root_acc_m_s2 = 80.0;           ///< ~8 g (jump landings stay below ~5 g); that teleport is 450 m/s²
  double max_root_angular_speed_rad_s = 25.0;
  double max_root_jump_m = 0.04;             ///< raw root position this far from the fit: a discontinuity
  double floor_penetration_tolerance_m = 0.12;  ///< retargeted feet dip 1–9 cm (SPEC §5.1)
  double max_root_tilt_deg = 180.0;          ///< root z-axis further than this from world up: upside-down
                                             ///< (180: off; a real roll holds 171°, docs/validator.md)
  // The implied joint torques (SPEC §5.1): per joint, |τ| / torque limit of the inverse dynamics below,
  // averaged over torque_window_s; above max_window_torque_ratio it is a violation (a motor exceeds its
  // rated peak for a moment, not several times over for a quarter second; on every 10-s window of the
  // real dev sets real captures reach 3.42×, at capture glitches: 4.0 clears them, docs/validator.md).
  double torque_window_s = 0.25;
  double max_window_torque_ratio = 4.0;
  // Contacts inferred when the motion has no flags: a group (heel/toe of a foot) is in contact when its
  // lowest sole is below contact_height_on_m and its horizontal speed below contact_speed_on_m_s; it
  // leaves contact above contact_height_off_m or contact_speed_off_m_s (hysteresis).
  double contact_height_on_m = 0.05;
  double contact_height_off_m = 0.07;
  double contact_speed_on_m_s = 0.8;
  double contact_speed_off_m_s = 1.2;
  /// A flagged group counts for the dynamics only while its lowest sole is below this: flags that claim
  /// contact for a foot in the air (a floating fake keeps its flags) do not hold the robot up.
  double contact_flag_max_height_m = 0.06;
  // Foot skate φ (SPEC §5.1: the mean horizontal foot speed over the reference's static-contact frames).
  // Its contact is its own, stricter than the dynamics': a foot is in static contact in a frame when both
  // its heel and toe groups are — by the flags, or by height alone (static_contact_height_on_m/off_m,
  // hysteresis; speed is ignored so that a planted foot that slides still counts), and, without flags,
  // low through ±static_contact_margin_s around the frame (an erosion: a swing foot skimming the floor
  // just after lift-off or before touch-down drops out). The speed a static frame contributes is the
  // median of the foot's speed over ±skate_median_half_s within the same contact (the stance core): the
  // few toe-off and landing frames at a contact's ends and single-frame capture jitter do not raise it, a
  // foot that slides for longer than that half-window does.
  double static_contact_height_on_m = 0.05;
  double static_contact_height_off_m = 0.07;
  double static_contact_margin_s = 0.05;
  double skate_median_half_s = 0.25;
  /// Bodies other than the feet may support the robot where a collision geom's lowest point is below
  /// this (kneeling, sitting, lying, hands on the floor: fall-and-get-up references). ≤ 0 disables.
  double body_support_height_m = 0.03;
  // Inverse dynamics.
  ContactDynamicsConfig dynamics;
  double id_rate_hz = 0;                     ///< 0: the motion's own frames; else resampled at this rate
  int max_violations_listed = 32;            ///< reasons kept (the count is always exact)
  double residual_window_s = 1.0;            ///< window of Stage1Result::residual_g_window_peak
};

}  // namespace han::validator
