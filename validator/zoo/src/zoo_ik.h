// Whole-body inverse kinematics for the zoo: damped least squares on MuJoCo Jacobians. The root's six
// dofs and the leg joints are solved so that both feet reach their poses, the whole-body centre of mass
// its horizontal target, and the root its height and orientation; all other joints are prescribed.
// With 18 tasks on 18 unknowns (for the G1) the solution is locally unique, so smooth targets give
// smooth joint trajectories.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "han/eip712/result.h"
#include "mujoco_env.h"
#include "zoo_body.h"

namespace han::validator::zoo {

/// Task-space targets for one frame.
struct PoseTargets {
  std::array<Eigen::Vector3d, 2> foot_pos;      ///< foot-body origins, world
  std::array<Eigen::Quaterniond, 2> foot_rot;   ///< foot-body orientations, world
  Eigen::Vector2d com_xy = Eigen::Vector2d::Zero();
  double root_z = 0;
  Eigen::Quaterniond root_rot = Eigen::Quaterniond::Identity();
  std::vector<double> joints;                   ///< profile order; leg entries are only the first guess
};

class WholeBodyIk {
 public:
  explicit WholeBodyIk(const ZooBody& body);

  /// Solves from the warm start in `qpos` (full nq, updated in place). Fails with `zoo_ik_failed` when
  /// the tasks are not met to 1e-7 within the iteration budget.
  Status solve(const PoseTargets& t, std::vector<double>& qpos);

  /// Whole-body CoM (world) of `qpos`.
  Eigen::Vector3d com(const std::vector<double>& qpos);

 private:
  void forward(const std::vector<double>& qpos);
  double residual(const PoseTargets& t, Eigen::VectorXd& e);
  void jacobian(Eigen::MatrixXd& J);

  const ZooBody& body_;
  DataPtr d_;
  std::vector<double> jacp_, jacr_;
};

/// Full qpos for a frame: root from targets, prescribed joints from `t.joints`.
std::vector<double> initial_qpos(const ZooBody& body, const PoseTargets& t);

}  // namespace han::validator::zoo
