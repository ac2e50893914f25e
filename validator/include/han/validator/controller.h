// The tracking-controller interface of stage 2: what the gate asks of any controller (the built-in
// residual-force tracker in tracker.h today, a learned policy later), and the reference it tracks.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

namespace han::validator {

/// The reference at the control rate, in the gate model's coordinates: one row per control sample of
/// qpos (nq), qvel (nv), qacc (nv); optional contact-consistent feedforward joint torques (nu, actuator
/// order) and the four reference contact flags. Built by the gate from a checked Motion.
struct TrackingReference {
  double dt = 0.002;  ///< seconds between samples (= the model timestep)
  int nq = 0, nv = 0, nu = 0;
  std::vector<double> qpos, qvel, qacc;
  std::vector<double> feedforward;                     ///< samples×nu, or empty
  std::vector<std::array<std::uint8_t, 4>> contacts;   ///< per sample, or empty
  std::vector<double> com, com_vel;                    ///< samples×3: whole-body CoM and its velocity

  int samples() const { return nq == 0 ? 0 : static_cast<int>(qpos.size() / static_cast<std::size_t>(nq)); }
  const double* qpos_at(int i) const { return qpos.data() + static_cast<std::ptrdiff_t>(i) * nq; }
  const double* qvel_at(int i) const { return qvel.data() + static_cast<std::ptrdiff_t>(i) * nv; }
  const double* qacc_at(int i) const { return qacc.data() + static_cast<std::ptrdiff_t>(i) * nv; }
  const double* feedforward_at(int i) const {
    return feedforward.empty() ? nullptr : feedforward.data() + static_cast<std::ptrdiff_t>(i) * nu;
  }
  const double* com_at(int i) const { return com.data() + static_cast<std::ptrdiff_t>(i) * 3; }
  const double* com_vel_at(int i) const { return com_vel.data() + static_cast<std::ptrdiff_t>(i) * 3; }
};

/// What a controller commands for one physics step.
struct ControlOutput {
  std::vector<double> torque;              ///< nu actuator torques, already inside the robot's limits
  std::array<double, 3> assist_force{};    ///< world-frame force on the whole-body CoM (N); zero = none
  std::array<double, 3> assist_torque{};   ///< world-frame torque (N·m)
};

/// A tracking controller. One instance per gate run (it may keep state); `reset` before the first step.
/// Implementations must be deterministic: same model, reference and states → same outputs, bit for bit.
class TrackingController {
 public:
  virtual ~TrackingController() = default;
  /// Called once with the (read-only, shared) model and the reference to track.
  virtual void reset(const mjModel* m, const TrackingReference& ref) = 0;
  /// Called before each physics step `step` (time step·dt); `d` holds the current state after
  /// mj_forward-level quantities (positions, velocities, kinematics, contacts) of that state.
  virtual void compute(const mjModel* m, const mjData* d, int step, ControlOutput& out) = 0;
  /// Stable name and parameters (part of the validatorId).
  virtual std::string name() const = 0;
  virtual nlohmann::json params() const = 0;
};

}  // namespace han::validator
