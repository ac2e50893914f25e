// The labelled motion zoo (SPEC §5.3): feasible motions produced by the project's own gait planner and
// whole-body IK on the robot's MJCF, and fakes made from them by transforms that apply to any motion.
// Everything here is deterministic: no RNG, no global state; two calls give bit-identical motions.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "han/eip712/result.h"
#include "han/validator/motion.h"
#include "han/validator/robot.h"

namespace han::validator {

/// One labelled zoo entry.
struct ZooMotion {
  std::string name;          ///< unique, file-name safe, e.g. "walk_0.5", "walk_0.5_timewarp3"
  bool feasible = false;     ///< the label: a G1 could execute it under physics
  std::string description;   ///< one line for humans (labels.json)
  Motion motion;
  std::string source;        ///< the feasible motion a fake was made from; empty for feasible ones
  /// True when the motion deliberately breaks the Motion invariants (a NaN): a reader must refuse its
  /// encoding, so the gate never runs on it. The confusion test expects a reader error.
  bool invalid_input = false;
};

/// Frame rate of every zoo motion (the public LAFAN1→G1 CSV convention).
inline constexpr double kZooFps = 30.0;
/// Default length of a feasible zoo motion.
inline constexpr double kZooDefaultDurationS = 10.0;

/// Names accepted by make_feasible, in zoo order: stand, squat_slow, squat_fast, weight_shift, wave_left,
/// wave_both, turn_in_place, step_in_place, walk_0.3, walk_0.5, walk_0.8.
std::vector<std::string> feasible_motion_names();

/// One feasible motion, built by planning (CoM/ZMP, footsteps, swing feet, arm trajectories) and
/// whole-body IK to the robot's joints; contact flags [LH, LT, RH, RT] follow the gait phases.
/// `duration_s` ≤ 0 means kZooDefaultDurationS; longer durations extend the periodic part (used for the
/// long time-warp sources). Fails with `zoo_unknown_motion` (field "name"), `zoo_robot_unsupported`
/// (a profile name the planner needs is missing) or `zoo_ik_failed` (field names the frame).
Result<Motion> make_feasible(const Robot& robot, const std::string& name, double duration_s = 0);

/// The whole zoo: every feasible motion, a flag-free variant, and every fake below made from them.
Result<std::vector<ZooMotion>> make_zoo(const Robot& robot);

// ---- Fake transforms. Each returns a copy of `m` changed only as described; times are clamped so that
// ---- the change fits inside the motion.

/// Root lifted by `lift_m` (smooth 0.25 s ramps) and held `hold_s` from `start_s`; joints and flags unchanged.
Motion make_floating(const Motion& m, double start_s = 3.0, double hold_s = 1.0, double lift_m = 0.3);

/// Root translated along world x at `speed_mps` from `start_s` on (reached after a 0.3 s smooth ramp)
/// while joints and flags stay as they are: planted feet slide.
Motion make_sliding(const Motion& m, double start_s = 2.0, double speed_mps = 1.0);

/// Root jumps by `jump_m` between two consecutive frames at `at_s` and stays there.
Motion make_teleport(const Motion& m, double at_s = 4.0, std::array<double, 3> jump_m = {0.5, 0.0, 0.0});

/// The same motion played `factor`× faster at the same fps (frames resampled: linear for positions and
/// joints, slerp for the root quaternion, contact flags from the nearest source frame).
Motion make_time_warp(const Motion& m, double factor);

/// Root lowered by `depth_m` in every frame (feet below the floor).
Motion make_ground_penetration(const Motion& m, double depth_m = 0.15);

/// The named joints driven `excess_rad` beyond their lower limit (for knees: bent backwards) for `hold_s`
/// from `start_s`, with smooth 0.3 s ramps. Fails with `zoo_robot_unsupported` for an unknown joint name.
Result<Motion> make_joint_limit_violation(const Robot& robot, const Motion& m,
                                          const std::vector<std::string>& joints, double excess_rad = 0.5,
                                          double start_s = 3.0, double hold_s = 2.0);

/// Root orientation rotated 180° about the world x axis (the robot upside down); positions unchanged.
Motion make_upside_down(const Motion& m);

/// A quiet NaN written into one frame; `column` follows the CSV layout (0–2 root xyz, 3–6 quaternion
/// x,y,z,w, then the joints). Breaks the Motion invariants on purpose (see ZooMotion::invalid_input).
Motion make_nan_frame(const Motion& m, int frame, int column = 2);

/// The motion without contact flags.
Motion strip_contacts(const Motion& m);

/// The fakes that apply to any motion, by name (`hanctl fake KIND`, `hanctl eval --fakes`): floating,
/// sliding, teleport, timewarp3, timewarp5, ground_penetration, knee_hyperextension (both knees past
/// their limit), upside_down, nan (a NaN in the middle frame).
const std::vector<std::string>& fake_kind_names();

/// Applies the named fake with its default parameters. Fails with `zoo_unknown_fake` (field "kind") or
/// `zoo_robot_unsupported` (the robot has no knee joints).
Result<Motion> make_fake(const Robot& robot, const std::string& kind, const Motion& m);

}  // namespace han::validator
