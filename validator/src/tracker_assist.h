// The residual-force part of the tracker: a PD wrench on the whole-body CoM and the root orientation
// toward the reference, bounded by B·m·g (force) and B·m·g·arm (torque). Internal to tracker.cpp.
#pragma once

#include <array>

#include <mujoco/mujoco.h>

#include "han/validator/controller.h"
#include "han/validator/robot.h"
#include "han/validator/tracker.h"

namespace han::validator {

struct AssistWrench {
  std::array<double, 3> force{};
  std::array<double, 3> torque{};
};

/// Whole-body CoM position and velocity of the state in `d` (after position and velocity stages).
void whole_body_com(const mjModel* m, const mjData* d, double com[3], double com_vel[3]);

class RootAssist {
 public:
  void reset(const mjModel* m, const Robot& robot, const TrackerConfig& c, const TrackingReference& ref);
  void update(const mjModel* m, const mjData* d, int i, AssistWrench& out) const;

 private:
  const TrackingReference* ref_ = nullptr;
  TrackerConfig c_;
  int root_qadr_ = 0, root_dadr_ = 0;
  double mass_ = 0;
  std::array<double, 9> inertia_{};  ///< whole-body inertia about the CoM at the first frame (world)
};

}  // namespace han::validator
