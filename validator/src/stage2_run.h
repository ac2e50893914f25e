// Stage 2 of the gate (SPEC §5.1), internal: the simulation under a controller, and the record of its
// MuJoCo inputs that bench_validator and test_tracker replay (the criterion and the result types are
// public, han/validator/stage2.h).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"
#include "han/validator/controller.h"
#include "han/validator/robot.h"
#include "han/validator/stage2.h"

namespace han::validator {

/// What a stage-2 run applied to MuJoCo, step by step (GateOptions::record_inputs): the commands, the
/// dof_damping in force (the controller's implicit joint damping) and the root's xfrc_applied (the assist
/// wrench), from the first state to the last stepped one. Replaying them with plain mj_step on a fresh
/// mjData (replay_stage2_inputs) redoes exactly the run's physics: bench_validator's baseline.
struct Stage2Inputs {
  int nq = 0, nv = 0, nu = 0, root_body = 0;
  std::vector<double> qpos0, qvel0;      ///< the first state
  std::vector<double> ctrl;              ///< steps × nu
  std::vector<double> dof_damping;       ///< steps × nv
  std::vector<double> xfrc_root;         ///< steps × 6
  std::vector<double> qpos_end, qvel_end;  ///< the state the last step left
  long steps() const { return nu == 0 ? 0 : static_cast<long>(ctrl.size() / static_cast<std::size_t>(nu)); }
};

/// Plain mj_step over `in` on `d` (reset to in's first state here) and `m` (its dof_damping is overwritten
/// each step: pass a copy of the gate's model). Fails with `replay_mismatch` when `m` or `d` do not have
/// the recorded sizes; MuJoCo errors are not caught (a benchmark's loop, nothing in between).
Status replay_stage2_inputs(mjModel* m, mjData* d, const Stage2Inputs& in);

/// Simulates from the reference's first state (positions and velocities) at the model timestep
/// (= ref.dt), stopping at the fall criterion or at the reference's end. `fps` is the evaluation rate
/// of the metrics (the motion's frame rate). The run works on its own copy of `m` (the controller's
/// joint damping is set on it each step); actuator commands are applied as given, so `m` should have
/// ctrllimited/forcelimited off for the limit to bind the received torque (the gate's model has).
/// Numerical instability (d->warning) is a failure, not an error; a MuJoCo error becomes
/// Error{"simulation_failed"}. `record`, when given, receives what each step applied (Stage2Inputs);
/// `progress`, when set, is called once per simulated second and at the end (GateOptions::progress).
Result<Stage2Result> run_stage2(const Robot& robot, const mjModel* m, const TrackingReference& ref,
                                TrackingController& controller, const FallCriterion& fall, double fps,
                                Stage2Inputs* record = nullptr,
                                const std::function<void(double, double)>& progress = {});

}  // namespace han::validator
