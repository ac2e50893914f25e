// Reference trajectories in MuJoCo's layout: a smooth interpolant of a Motion and its resampling to a
// control rate with finite-difference velocities and accelerations.
//
// Interpolation: root position and joints by not-a-knot cubic splines over the frames (C2; reproduces
// cubic polynomials exactly; 2 frames: linear, 3: quadratic); root rotation by the same spline on the
// four quaternion components (sign-aligned frame to frame, so q and −q never flip), then normalised — a
// smooth C2 rotation curve through every frame, unlike slerp, whose angular velocity jumps at frames.
//
// Velocities and accelerations (MuJoCo 2.2.2 free-joint convention, checked by tests/validator/
// test_motion_resample.cpp against mj_integratePos): qvel of a free joint is [v_world(3), ω_local(3)] —
// linear velocity of the body origin in the WORLD frame, angular velocity in the body's LOCAL frame; qacc
// is the time derivative of those components. Both come from finite differences of the resampled qpos
// (mj_differentiatePos): with forward differences v_{k+½} = diff(q_k, q_{k+1})/h,
// qvel_k = (v_{k−½} + v_{k+½})/2 and qacc_k = (v_{k+½} − v_{k−½})/h; the end samples copy their neighbour.
// (The angular v_{k±½} are both expressed in q_k's frame: a rotation's axis is the same in either frame.)
#pragma once

#include <span>
#include <vector>

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"
#include "han/validator/motion.h"
#include "han/validator/robot.h"

namespace han::validator {

/// Where a motion's numbers go in qpos/qvel. From a Robot, or built by hand for another model.
struct QposLayout {
  int nq = 0;
  int nv = 0;
  int root_qpos_adr = 0;          ///< free joint: pos(3) then quat wxyz(4)
  int root_dof_adr = 0;           ///< free joint: v_world(3) then ω_local(3)
  std::vector<int> joint_qpos_adr;  ///< per motion joint
  std::vector<int> joint_dof_adr;   ///< per motion joint
  std::vector<double> qpos0;      ///< the model's qpos0: fills entries the motion does not set
  std::vector<int> joint_ids;     ///< model joint id per motion joint
};

/// Layout of `robot` (its root body's free joint and joint_qpos_adr / joint_dof_adr).
Result<QposLayout> qpos_layout(const Robot& robot);
/// Layout for a model whose root body `root_body_id` has a free joint; `joint_ids` in motion order.
Result<QposLayout> qpos_layout(const mjModel* m, int root_body_id, std::span<const int> joint_ids);

/// Sampled states: sample k at time k / rate_hz, arrays row-major (sample k at [k·nq, (k+1)·nq)).
struct StateTrajectory {
  double rate_hz = 0;
  int nq = 0;
  int nv = 0;
  int count = 0;
  std::vector<double> qpos;
  std::vector<double> qvel;
  std::vector<double> qacc;

  const double* qpos_at(int k) const { return qpos.data() + static_cast<std::size_t>(k) * nq; }
  const double* qvel_at(int k) const { return qvel.data() + static_cast<std::size_t>(k) * nv; }
  const double* qacc_at(int k) const { return qacc.data() + static_cast<std::size_t>(k) * nv; }
  double time_at(int k) const { return k / rate_hz; }
};

/// The spline interpolant of a motion in a layout. Immutable after construction; eval is thread-safe.
class MotionSpline {
 public:
  /// Precondition: `motion` valid (a reader built it), joint count = layout's.
  MotionSpline(const Motion& motion, QposLayout layout);

  double duration_s() const { return duration_; }
  const QposLayout& layout() const { return layout_; }
  /// Writes the full qpos (nq values) at time `t` (clamped to [0, duration]) into `qpos`.
  void eval_qpos(double t, double* qpos) const;

 private:
  QposLayout layout_;
  double fps_ = 30;
  double duration_ = 0;
  int frames_ = 0;
  int channels_ = 0;           // 3 root pos + 4 quat + joints
  std::vector<double> y_;      // frames × channels
  std::vector<double> m2_;     // second derivatives, frames × channels
};

/// Samples at `rate_hz` from t = 0 to the last whole sample ≤ duration (count = floor(duration·rate)+1),
/// with velocities and accelerations as described above. `m` is used only for mj_differentiatePos.
/// Fails with `resample_bad_rate` for a rate ≤ 0 or not finite.
Result<StateTrajectory> resample(const Motion& motion, const QposLayout& layout, const mjModel* m,
                                 double rate_hz);

/// The same from an existing spline.
Result<StateTrajectory> resample(const MotionSpline& spline, const mjModel* m, double rate_hz);

}  // namespace han::validator
