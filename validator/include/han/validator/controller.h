// The tracking-controller interface of stage 2: what the gate asks of any controller (the built-in
// residual-force tracker in tracker.h today, a learned policy later), and the reference it tracks.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/validator/mujoco_types.h"

namespace han::validator {

struct Robot;

/// The reference at the control rate, in the gate model's coordinates: one row per control sample of
/// qpos (nq), qvel (nv), qacc (nv); optional contact-consistent feedforward joint torques (nu, actuator
/// order), the base wrench the reference's contacts cannot explain, and the four reference contact flags.
/// Built by the gate from a checked Motion.
struct TrackingReference {
  double dt = 0.002;  ///< seconds between samples (= the model timestep)
  int nq = 0, nv = 0, nu = 0;
  std::vector<double> qpos, qvel, qacc;
  /// nv: the velocity a run starts from, or empty for qvel_at(0). build_tracking_reference averages qvel
  /// over the first reference_smoothing_s: a capture glitch in an episode's first frames is not the
  /// motion's velocity, and a robot started at it is thrown before the controller can act.
  std::vector<double> qvel_start;
  std::vector<double> feedforward;                     ///< samples×nu, or empty
  std::vector<std::array<std::uint8_t, 4>> contacts;   ///< per sample, or empty
  std::vector<double> com, com_vel;                    ///< samples×3: whole-body CoM and its velocity
  std::vector<double> ang_vel;                         ///< samples×3: composite-inertia-averaged ω (world)
  /// samples×6: the residual base wrench of the reference's contact-consistent inverse dynamics, as a
  /// world force at the whole-body CoM (N) and a world torque (N·m); empty when not computed.
  std::vector<double> residual;

  int samples() const { return nq == 0 ? 0 : static_cast<int>(qpos.size() / static_cast<std::size_t>(nq)); }
  const double* qpos_at(int i) const { return qpos.data() + static_cast<std::ptrdiff_t>(i) * nq; }
  const double* qvel_at(int i) const { return qvel.data() + static_cast<std::ptrdiff_t>(i) * nv; }
  const double* qacc_at(int i) const { return qacc.data() + static_cast<std::ptrdiff_t>(i) * nv; }
  const double* start_qvel() const { return qvel_start.empty() ? qvel_at(0) : qvel_start.data(); }
  const double* feedforward_at(int i) const {
    return feedforward.empty() ? nullptr : feedforward.data() + static_cast<std::ptrdiff_t>(i) * nu;
  }
  const double* com_at(int i) const { return com.data() + static_cast<std::ptrdiff_t>(i) * 3; }
  const double* com_vel_at(int i) const { return com_vel.data() + static_cast<std::ptrdiff_t>(i) * 3; }
  const double* ang_vel_at(int i) const { return ang_vel.data() + static_cast<std::ptrdiff_t>(i) * 3; }
  const double* residual_at(int i) const {
    return residual.empty() ? nullptr : residual.data() + static_cast<std::ptrdiff_t>(i) * 6;
  }
};

/// What a controller commands for one physics step. The joint receives torque[a] − joint_damping[a]·q̇
/// with q̇ the velocity at the end of the step (MuJoCo integrates the damping implicitly, which keeps stiff
/// gains stable at the control rate); that received torque is what the robot's torque limit bounds and
/// what stage 2 reports against it. The simulation does not clamp the command.
struct ControlOutput {
  std::vector<double> torque;              ///< nu actuator commands (N·m)
  std::vector<double> joint_damping;       ///< nu, N·m·s/rad on each actuator's dof this step; empty = none
  std::array<double, 3> assist_force{};    ///< world-frame force on the whole-body CoM (N); zero = none
  std::array<double, 3> assist_torque{};   ///< world-frame torque (N·m)
};

/// A tracking controller. One instance per gate run (it may keep state); `reset` before the first step.
/// Implementations must be deterministic: same model, reference and states → same outputs, bit for bit.
/// They must not throw (the gate runs them inside its MuJoCo guard, which only catches MuJoCo errors).
class TrackingController {
 public:
  virtual ~TrackingController() = default;
  /// Called once with the (read-only, shared) model and the reference to track. `scratch` is an mjData
  /// of `m`, freshly reset, for set-up computations (the mass matrix at the first frame, say) so that a
  /// controller need not allocate one; the gate reuses it after the call, so do not keep it.
  virtual void reset(const mjModel* m, const TrackingReference& ref, mjData* scratch) = 0;
  /// Called before each physics step `step` (time step·dt); `d` holds the current state after
  /// mj_forward-level quantities (positions, velocities, kinematics, contacts) of that state.
  virtual void compute(const mjModel* m, const mjData* d, int step, ControlOutput& out) = 0;
  /// Stable name and parameters (part of the validatorId).
  virtual std::string name() const = 0;
  virtual nlohmann::json params() const = 0;
};

/// Makes one controller per gate run for the gate's robot and an assist budget B (fraction of m·g; 0 =
/// pure physics). The gate hashes name() and params() of the controllers it makes into the validatorId,
/// so they must describe everything that decides the controller's output. Shared by all runs: `make` is
/// called from many threads at once.
class ControllerFactory {
 public:
  virtual ~ControllerFactory() = default;
  virtual std::unique_ptr<TrackingController> make(const Robot& robot, double assist_budget) const = 0;
};

}  // namespace han::validator
