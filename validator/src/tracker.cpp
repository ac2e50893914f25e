// Residual force control: joint PD with implicit damping + contact-consistent feedforward, the received
// torque kept within the limits, and a bounded world wrench on the whole-body CoM toward the reference
// (tracker.h).
#include "han/validator/tracker.h"
#include "mujoco_env.h"

#include <algorithm>
#include <cmath>

#include "gate_json.h"
#include "tracker_assist.h"
#include "tracker_balance.h"

namespace han::validator {
namespace {

class ResidualForceTracker final : public TrackingController {
 public:
  ResidualForceTracker(const Robot& robot, const TrackerConfig& c) : robot_(robot), c_(c) {}

  void reset(const mjModel* m, const TrackingReference& ref, mjData* scratch) override {
    ref_ = &ref;
    assist_.reset(m, robot_, c_, ref);
    balance_.reset(m, robot_);
    setup_joint_gains(m, ref, scratch);
    outer_every_ = std::max(1, static_cast<int>(std::lround(1.0 / (c_.outer_rate_hz * ref.dt))));
  }

  void compute(const mjModel* m, const mjData* d, int step, ControlOutput& out) override {
    const int i = std::min(step, ref_->samples() - 1);
    out.torque.assign(static_cast<std::size_t>(m->nu), 0.0);
    out.joint_damping.assign(static_cast<std::size_t>(m->nu), 0.0);
    extra_.assign(static_cast<std::size_t>(m->nu), 0.0);
    const bool assist_now = c_.assist_budget > 0 && step % outer_every_ == 0;
    if (assist_now || c_.balance_gain > 0) {
      const Centroidal c = centroidal_state(m, d);
      const AssistWrench pd = assist_.pd(d, i, c);
      if (c_.balance_gain > 0) balance_.add(m, d, scaled(pd, c_.balance_gain), c.com.data(), extra_);
      if (assist_now) assist_.update(i, pd, held_);
    }
    joint_torques(d, i, out);
    out.assist_force = held_.force;
    out.assist_torque = held_.torque;
  }

  std::string name() const override { return "residual_force_tracker"; }
  nlohmann::json params() const override { return to_json(c_); }

 private:
  struct JointGain {
    int qadr, dadr;
    double kp, kd, limit;
  };

  // kp from the torque limit; kd damps the dof's own inertia (mass-matrix diagonal at the first frame,
  // armature included) at the configured ratio, so light wrists and heavy hips are damped alike.
  void setup_joint_gains(const mjModel* m, const TrackingReference& ref, mjData* scratch) {
    mju_copy(scratch->qpos, ref.qpos_at(0), m->nq);
    mj_forward(m, scratch);
    std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * m->nv);
    mj_fullM(m, full.data(), scratch->qM);
    gains_.assign(static_cast<std::size_t>(m->nu), JointGain{});
    for (std::size_t k = 0; k < robot_.joint_qpos_adr.size(); ++k) {
      const int dof = robot_.joint_dof_adr[k];
      const double limit = robot_.profile.torque_limits[k];
      const double kp = c_.kp_per_limit * limit;
      const double inertia = full[static_cast<std::size_t>(dof) * m->nv + dof];
      gains_[static_cast<std::size_t>(robot_.actuator_ids[k])] = {robot_.joint_qpos_adr[k], dof, kp,
                                                                  2.0 * c_.damping_ratio * std::sqrt(kp * inertia), limit};
    }
  }

  // The joint is to receive clip(kp·e + kd·(q̇_ref − q̇) + ff). The −kd·q̇ part is integrated implicitly
  // (damping kd on the dof, so it acts on the end-of-step velocity: stiff gains stay stable at 500 Hz);
  // the command adds kd·q̇ back so that what the joint receives is the clipped torque. A saturated joint
  // gets no damping that step: it receives exactly its limit.
  void joint_torques(const mjData* d, int i, ControlOutput& out) const {
    const double* qr = ref_->qpos_at(i);
    const double* vr = ref_->qvel_at(i);
    const double* ff = ref_->feedforward_at(i);
    for (std::size_t a = 0; a < gains_.size(); ++a) {
      const JointGain& g = gains_[a];
      const double v = d->qvel[g.dadr];
      double t = g.kp * (qr[g.qadr] - d->qpos[g.qadr]) + g.kd * (vr[g.dadr] - v) + extra_[a];
      if (ff != nullptr) t += c_.feedforward_gain * ff[a];
      if (std::abs(t) < g.limit) {
        out.torque[a] = t + g.kd * v;
        out.joint_damping[a] = g.kd;
      } else {
        out.torque[a] = std::copysign(g.limit, t);
      }
    }
  }

  const Robot& robot_;
  TrackerConfig c_;
  const TrackingReference* ref_ = nullptr;
  std::vector<JointGain> gains_;
  static AssistWrench scaled(AssistWrench w, double k) {
    mju_scl3(w.force.data(), w.force.data(), k);
    mju_scl3(w.torque.data(), w.torque.data(), k);
    return w;
  }

  RootAssist assist_;
  LegBalance balance_;
  AssistWrench held_;
  std::vector<double> extra_;  ///< balance-layer torques this step, actuator order
  int outer_every_ = 1;
};

class ResidualForceTrackerFactory final : public ControllerFactory {
 public:
  explicit ResidualForceTrackerFactory(const TrackerConfig& c) : c_(c) {}
  std::unique_ptr<TrackingController> make(const Robot& robot, double assist_budget) const override {
    TrackerConfig c = c_;
    c.assist_budget = assist_budget;
    return make_residual_force_tracker(robot, c);
  }

 private:
  TrackerConfig c_;
};

}  // namespace

Result<TrackerConfig> tracker_config_from_json(const nlohmann::json& j, const std::string& field) {
  TrackerConfig c;
  JsonFields f(j, field);
  f.number("kp_per_limit", c.kp_per_limit, 0, 1e4);
  f.number("damping_ratio", c.damping_ratio, 0, 100);
  f.number("feedforward_gain", c.feedforward_gain, 0, 10);
  f.number("pd_rate_hz", c.pd_rate_hz, 50, 10000);
  f.number("outer_rate_hz", c.outer_rate_hz, 1, 10000);
  f.number("assist_budget", c.assist_budget, 0, 10);
  f.number("assist_torque_arm_m", c.assist_torque_arm_m, 0, 10);
  f.number("com_kp", c.com_kp, 0, 1e5);
  f.number("com_kd", c.com_kd, 0, 1e4);
  f.number("rot_kp", c.rot_kp, 0, 1e5);
  f.number("rot_kd", c.rot_kd, 0, 1e4);
  f.number("residual_feedforward_gain", c.residual_feedforward_gain, 0, 10);
  f.number("balance_gain", c.balance_gain, 0, 10);
  f.number("reference_smoothing_s", c.reference_smoothing_s, 0, 1);
  f.integer("reference_dynamics_stride", c.reference_dynamics_stride, 1, 100);
  f.number("assist_deadband_m", c.assist_deadband_m, 0, 1);
  f.number("assist_deadband_rad", c.assist_deadband_rad, 0, 1);
  if (auto e = f.finish()) return *e;
  return c;
}

nlohmann::json to_json(const TrackerConfig& c) {
  return {{"kp_per_limit", c.kp_per_limit},   {"damping_ratio", c.damping_ratio},
          {"feedforward_gain", c.feedforward_gain}, {"pd_rate_hz", c.pd_rate_hz},
          {"outer_rate_hz", c.outer_rate_hz}, {"assist_budget", c.assist_budget},
          {"assist_torque_arm_m", c.assist_torque_arm_m}, {"com_kp", c.com_kp},
          {"com_kd", c.com_kd},               {"rot_kp", c.rot_kp},
          {"rot_kd", c.rot_kd},               {"residual_feedforward_gain", c.residual_feedforward_gain},
          {"balance_gain", c.balance_gain},   {"reference_smoothing_s", c.reference_smoothing_s},
          {"reference_dynamics_stride", c.reference_dynamics_stride},
          {"assist_deadband_m", c.assist_deadband_m},
          {"assist_deadband_rad", c.assist_deadband_rad}};
}

std::unique_ptr<TrackingController> make_residual_force_tracker(const Robot& robot, const TrackerConfig& c) {
  return std::make_unique<ResidualForceTracker>(robot, c);
}

std::shared_ptr<const ControllerFactory> residual_force_tracker_factory(const TrackerConfig& c) {
  return std::make_shared<ResidualForceTrackerFactory>(c);
}

}  // namespace han::validator
