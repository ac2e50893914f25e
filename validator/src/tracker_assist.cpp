#include "tracker_assist.h"

#include <cmath>


namespace han::validator {
namespace {

// Scales v down to norm ≤ cap.
void clip_norm(double v[3], double cap) {
  const double n = mju_norm3(v);
  if (n > cap) mju_scl3(v, v, cap / n);
}

// Fraction of an error vector beyond a dead band: 0 inside, → 1 far outside (1 when there is no band).
double beyond_band(const double e[3], double band) {
  if (band <= 0) return 1.0;
  const double n = mju_norm3(e);
  return n <= band ? 0.0 : 1.0 - band / n;
}

}  // namespace

void RootAssist::reset(const mjModel* m, const Robot& robot, const TrackerConfig& c, const TrackingReference& ref) {
  ref_ = &ref;
  c_ = c;
  const int jnt = m->body_jntadr[robot.root_body_id];
  root_qadr_ = m->jnt_qposadr[jnt];
    weight_ = mass_of(m) * gravity_of(m);
}

AssistWrench RootAssist::pd(const mjData* d, int i, const Centroidal& c) const {
  AssistWrench w;
  double* f = w.force.data();
  double dv[3];
  mju_sub3(f, ref_->com_at(i), c.com.data());
  mju_sub3(dv, ref_->com_vel_at(i), c.com_vel.data());
  const double gain = beyond_band(f, c_.assist_deadband_m) * c.mass;
  mju_scl3(f, f, c_.com_kp * gain);
  mju_addToScl3(f, dv, c_.com_kd * gain);

  const double* qr = ref_->qpos_at(i) + root_qadr_;
  const double* qs = d->qpos + root_qadr_;
  double qinv[4], qerr[4], rotvec[3], acc[3];
  mju_negQuat(qinv, qs + 3);
  mju_mulQuat(qerr, qr + 3, qinv);
  mju_quat2Vel(rotvec, qerr, 1.0);
  mju_sub3(acc, ref_->ang_vel_at(i), c.ang_vel.data());
  const double rot_gain = beyond_band(rotvec, c_.assist_deadband_rad);
  mju_scl3(acc, acc, c_.rot_kd * rot_gain);
  mju_addToScl3(acc, rotvec, c_.rot_kp * rot_gain);
  mju_mulMatVec(w.torque.data(), c.inertia.data(), acc, 3, 3);
  return w;
}

void RootAssist::update(int i, const AssistWrench& pd, AssistWrench& out) const {
  out = AssistWrench{};
  const double cap = c_.assist_budget * weight_;
  if (!(cap > 0)) return;
  out = pd;
  if (const double* res = ref_->residual_at(i)) {
    mju_addToScl3(out.force.data(), res, c_.residual_feedforward_gain);
    mju_addToScl3(out.torque.data(), res + 3, c_.residual_feedforward_gain);
  }
  clip_norm(out.force.data(), cap);
  clip_norm(out.torque.data(), cap * c_.assist_torque_arm_m);
}

}  // namespace han::validator
