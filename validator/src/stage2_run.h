// Stage 2 of the gate (SPEC §5.1), internal: the simulation under a controller (the criterion and the
// result types are public, han/validator/stage2.h).
#pragma once

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"
#include "han/validator/controller.h"
#include "han/validator/robot.h"
#include "han/validator/stage2.h"

namespace han::validator {

/// Simulates from the reference's first state (positions and velocities) at the model timestep
/// (= ref.dt), stopping at the fall criterion or at the reference's end. `fps` is the evaluation rate
/// of the metrics (the motion's frame rate). The run works on its own copy of `m` (the controller's
/// joint damping is set on it each step); actuator commands are applied as given, so `m` should have
/// ctrllimited/forcelimited off for the limit to bind the received torque (the gate's model has).
/// Numerical instability (d->warning) is a failure, not an error; a MuJoCo error becomes
/// Error{"simulation_failed"}. `record`, when given, receives what each step applied (Stage2Inputs).
Result<Stage2Result> run_stage2(const Robot& robot, const mjModel* m, const TrackingReference& ref,
                                TrackingController& controller, const FallCriterion& fall, double fps,
                                Stage2Inputs* record = nullptr);

}  // namespace han::validator
