// Builds the TrackingReference the controller follows: the motion resampled to the control rate, the
// reference contacts (from stage 1), the contact-consistent feedforward torques and the whole-body CoM.
#pragma once

#include "han/eip712/result.h"
#include "han/validator/controller.h"
#include "han/validator/motion.h"
#include "han/validator/robot.h"
#include "stage1_result.h"

namespace han::validator {

/// `m` is the gate's model (its timestep is the control period). `stage1` supplies the contacts. The
/// accelerations the inverse dynamics uses are averaged over ±`accel_smoothing_s` (0 = none): the
/// single-frame jitter of real captures would otherwise show up as feedforward torque and residual
/// wrench spikes that no motion needs. The inverse dynamics (feedforward, residual wrench, CoM, its
/// velocity, ω̄) is solved at every `dynamics_stride`-th sample, the last and both sides of every contact
/// change, and linear in between (TrackerConfig::reference_dynamics_stride; 1 = every sample).
/// `scratch`, when given, is an mjData of `m` for the kinematics (left in an arbitrary state); otherwise
/// it makes its own.
Result<TrackingReference> build_tracking_reference(const Robot& robot, const mjModel* m, const Motion& motion,
                                                   const Stage1Result& stage1, const Stage1Config& s1config,
                                                   double accel_smoothing_s = 0, int dynamics_stride = 1,
                                                   mjData* scratch = nullptr);

}  // namespace han::validator
