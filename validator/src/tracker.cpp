// Residual force control: joint stable-PD + contact-consistent feedforward, clipped to the torque limits,
// and a bounded world wrench on the whole-body CoM toward the reference (tracker.h).
#include "han/validator/tracker.h"

#include <algorithm>
#include <cmath>

#include "gate_json.h"
#include "tracker_assist.h"

namespace han::validator {
namespace {

class ResidualForceTracker final : public TrackingController {
 public:
  ResidualForceTracker(const Robot& robot, const TrackerConfig& c) : robot_(robot), c_(c) {}

  void reset(const mjModel* m, const TrackingReference& ref) override {
    ref_ = &ref;
    assist_.reset(m, robot_, c_, ref);
    setup_joint_gains(m, ref);
    outer_every_ = std::max(1, static_cast<int>(std::lround(1.0 / (c_.outer_rate_hz * ref.dt))));
  }

  void compute(const mjModel* m, const mjData* d, int step, ControlOutput& out) override {
    const int i = std::min(step, ref_->samples() - 1);
    out.torque.assign(static_cast<std::size_t>(m->nu), 0.0);
    joint_torques(m, d, i, out.torque);
    if (step % outer_every_ == 0) assist_.update(m, d, i, held_);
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

  // kp from the torque limit; kd critically damped against the dof's own inertia at the first frame
  // (mass-matrix diagonal, armature included), so light wrists and heavy hips are damped alike.
  void setup_joint_gains(const mjModel* m, const TrackingReference& ref) {
    DataPtr scratch = make_data(m);
    mju_copy(scratch->qpos, ref.qpos_at(0), m->nq);
    mj_forward(m, scratch.get());
    std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * m->nv);
    mj_fullM(m, full.data(), scratch->qM);
    gains_.assign(static_cast<std::size_t>(m->nu), JointGain{});
    for (std::size_t k = 0; k < robot_.joint_qpos_adr.size(); ++k) {
      const int act = robot_.actuator_ids[k];
      const int dof = robot_.joint_dof_adr[k];
      const double limit = robot_.profile.torque_limits[k];
      const double kp = c_.kp_per_limit * limit;
      const double inertia = full[static_cast<std::size_t>(dof) * m->nv + dof];
      gains_[act] = {robot_.joint_qpos_adr[k], dof, kp, 2.0 * c_.damping_ratio * std::sqrt(kp * inertia), limit};
    }
  }

  // Stable PD (Tan et al. 2011, position term one step ahead): stiff gains stay stable at 500 Hz.
  void joint_torques(const mjModel* m, const mjData* d, int i, std::vector<double>& tau) const {
    const double* qr = ref_->qpos_at(i);
    const double* vr = ref_->qvel_at(i);
    const double* ff = ref_->feedforward_at(i);
    const double dt = m->opt.timestep;
    for (int a = 0; a < m->nu; ++a) {
      const JointGain& g = gains_[a];
      const double v = d->qvel[g.dadr];
      double t = g.kp * (qr[g.qadr] - d->qpos[g.qadr] - dt * v) + g.kd * (vr[g.dadr] - v);
      if (ff != nullptr) t += c_.feedforward_gain * ff[a];
      tau[a] = std::clamp(t, -g.limit, g.limit);
    }
  }

  const Robot& robot_;
  TrackerConfig c_;
  const TrackingReference* ref_ = nullptr;
  std::vector<JointGain> gains_;
  RootAssist assist_;
  AssistWrench held_;
  int outer_every_ = 10;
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
          {"rot_kd", c.rot_kd},               {"assist_deadband_m", c.assist_deadband_m},
          {"assist_deadband_rad", c.assist_deadband_rad}};
}

std::unique_ptr<TrackingController> make_residual_force_tracker(const Robot& robot, const TrackerConfig& c) {
  return std::make_unique<ResidualForceTracker>(robot, c);
}

}  // namespace han::validator
