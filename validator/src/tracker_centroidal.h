// Whole-body (centroidal) quantities of one state: the CoM and its velocity, the rotational inertia about
// the CoM and the composite-inertia-averaged angular velocity ω̄ = I⁻¹·L (L the angular momentum about
// the CoM). The root assist acts on these; the tracking reference stores them per sample. Internal.
#pragma once

#include <array>

#include <mujoco/mujoco.h>

#include "mujoco_env.h"  // gravity_of, mass_of

namespace han::validator {

struct Centroidal {
  double mass = 0;
  std::array<double, 3> com{}, com_vel{}, ang_vel{};
  std::array<double, 9> inertia{};  ///< about the CoM, world frame, row-major
};

/// `d` needs kinematics, mj_comPos and mj_comVel of its state (mj_step1 or mj_forward provide them).
Centroidal centroidal_state(const mjModel* m, const mjData* d);

}  // namespace han::validator
