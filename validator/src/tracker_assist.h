// The residual-force part of the tracker: a wrench on the whole-body CoM toward the reference — PD on the
// CoM and on the root orientation (against the composite-inertia-averaged angular velocity), plus the
// reference's own residual base wrench fed forward — bounded by B·m·g (force) and B·m·g·arm (torque).
// Internal to tracker.cpp.
#pragma once

#include <array>

#include <mujoco/mujoco.h>

#include "han/validator/controller.h"
#include "han/validator/robot.h"
#include "han/validator/tracker.h"
#include "tracker_centroidal.h"

namespace han::validator {

struct AssistWrench {
  std::array<double, 3> force{};
  std::array<double, 3> torque{};
};

class RootAssist {
 public:
  void reset(const mjModel* m, const Robot& robot, const TrackerConfig& c, const TrackingReference& ref);
  /// The PD part alone (no residual, no bound) for the state in `d` (after mj_step1), whose centroidal
  /// quantities are `c`, toward reference sample `i`.
  AssistWrench pd(const mjData* d, int i, const Centroidal& c) const;
  /// `pd` plus the reference's residual wrench fed forward, bounded by the budget.
  void update(int i, const AssistWrench& pd, AssistWrench& out) const;

  const TrackingReference* ref_ = nullptr;
  TrackerConfig c_;
  int root_qadr_ = 0;
  double weight_ = 0;  ///< m·g
};

}  // namespace han::validator
