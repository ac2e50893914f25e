// From a timeline of task-space targets to a Motion: sample at the zoo's fps, solve the whole-body IK
// frame by frame (each warm-started from the previous one), record root, joints and contact flags.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "han/eip712/result.h"
#include "han/validator/motion.h"
#include "zoo_body.h"
#include "zoo_gait.h"
#include "zoo_ik.h"

namespace han::validator::zoo {

struct FrameTargets {
  PoseTargets pose;
  std::array<bool, 4> contacts{true, true, true, true};  ///< [left heel, left toe, right heel, right toe]
};

using Timeline = std::function<FrameTargets(double t)>;

/// Frames at t = i / fps for i = 0 … round(duration·fps).
Result<Motion> solve_timeline(const ZooBody& body, double duration_s, const Timeline& timeline);

/// Both feet at their nominal placements, CoM above the middle of the two support centres, root upright
/// at `root_z`, the nominal joints.
FrameTargets standing_targets(const ZooBody& body, double root_z);

/// Feet, contacts and heading from a gait sample; CoM `com_xy`, root at `root_z` with the feet's mean yaw.
FrameTargets gait_targets(const ZooBody& body, const GaitSample& g, const Eigen::Vector2d& com_xy, double root_z);

/// Whole-body CoM height of the standing targets at `root_z` (the pendulum height for preview control).
Result<double> standing_com_height(const ZooBody& body, double root_z);

/// Profile joint index by name or `zoo_robot_unsupported`.
Result<int> require_joint(const ZooBody& body, const std::string& name);

}  // namespace han::validator::zoo
