#include "tracker_balance.h"

namespace han::validator {

void LegBalance::reset(const mjModel* m, const Robot& robot) {
  foot_body_ = robot.foot_body_ids;
  dof_actuator_.assign(static_cast<std::size_t>(m->nv), -1);
  for (std::size_t k = 0; k < robot.actuator_ids.size(); ++k) {
    dof_actuator_[static_cast<std::size_t>(robot.joint_dof_adr[k])] = robot.actuator_ids[k];
  }
  jacp_.assign(static_cast<std::size_t>(3 * m->nv), 0.0);
  jacr_.assign(jacp_.size(), 0.0);
}

std::array<bool, 2> LegBalance::feet_touching(const mjModel* m, const mjData* d) const {
  std::array<bool, 2> touch{false, false};
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    for (std::size_t f = 0; f < 2; ++f) {
      if ((b1 == 0 && b2 == foot_body_[f]) || (b2 == 0 && b1 == foot_body_[f])) touch[f] = true;
    }
  }
  return touch;
}

void LegBalance::add(const mjModel* m, const mjData* d, const AssistWrench& w, const double com[3],
                     std::vector<double>& tau) {
  const std::array<bool, 2> touch = feet_touching(m, d);
  const int n = static_cast<int>(touch[0]) + static_cast<int>(touch[1]);
  if (n == 0) return;
  for (std::size_t f = 0; f < 2; ++f) {
    if (!touch[f]) continue;
    const int body = foot_body_[f];
    // This foot's share: force F/n at the foot, and the torque that leaves T/n about the CoM.
    double force[3], arm[3], moment[3], torque[3];
    mju_scl3(force, w.force.data(), 1.0 / n);
    mju_sub3(arm, d->xpos + 3 * body, com);
    mju_cross(moment, arm, force);
    mju_scl3(torque, w.torque.data(), 1.0 / n);
    mju_subFrom3(torque, moment);
    mj_jacBody(m, d, jacp_.data(), jacr_.data(), body);
    for (int dof = 0; dof < m->nv; ++dof) {
      const int a = dof_actuator_[static_cast<std::size_t>(dof)];
      if (a < 0) continue;
      double g = 0;
      for (int r = 0; r < 3; ++r) g += jacp_[static_cast<std::size_t>(r * m->nv + dof)] * force[r] +
                                       jacr_[static_cast<std::size_t>(r * m->nv + dof)] * torque[r];
      tau[static_cast<std::size_t>(a)] -= g;
    }
  }
}

}  // namespace han::validator
