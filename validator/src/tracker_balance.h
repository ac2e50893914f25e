// The tracker's balance layer: the correction wrench of the root assist's PD (CoM and root orientation
// toward the reference), realised through the legs — joint torques −Jᵀ·w at each foot touching the floor
// (Jacobian transpose, virtual model control), so that the ground pushes the body toward the reference
// instead of a force on the base. At B = 0 it is the tracker's only balance strategy; at B > 0 it takes
// part of the assist's work. Internal to tracker.cpp.
#pragma once

#include <array>
#include <vector>

#include <mujoco/mujoco.h>

#include "han/validator/robot.h"
#include "tracker_assist.h"

namespace han::validator {

class LegBalance {
 public:
  void reset(const mjModel* m, const Robot& robot);
  /// Adds to `tau` (nu, actuator order) the leg torques that make the feet in contact push the body
  /// with `w` (world force at the CoM `com`, world torque), shared equally by those feet.
  void add(const mjModel* m, const mjData* d, const AssistWrench& w, const double com[3], std::vector<double>& tau);

 private:
  std::array<bool, 2> feet_touching(const mjModel* m, const mjData* d) const;

  std::array<int, 2> foot_body_{-1, -1};
  std::vector<int> dof_actuator_;  ///< actuator driving each dof, −1 for none
  std::vector<double> jacp_, jacr_;
};

}  // namespace han::validator
