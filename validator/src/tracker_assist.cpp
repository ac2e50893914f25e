#include "tracker_assist.h"

#include <cmath>

namespace han::validator {
namespace {

constexpr double kGravity = 9.81;

// Scales v down to norm ≤ cap.
void clip_norm(double v[3], double cap) {
  const double n = mju_norm3(v);
  if (n > cap) mju_scl3(v, v, cap / n);
}

// World angular velocity of the free root: MuJoCo stores it in the body frame.
void root_omega_world(const double* qpos_root, const double* qvel_root, double out[3]) {
  double rot[9];
  mju_quat2Mat(rot, qpos_root + 3);
  mju_mulMatVec(out, rot, qvel_root + 3, 3, 3);
}

// Fraction of an error vector beyond a dead band: 0 inside, → 1 far outside.
double beyond_band(const double e[3], double band) {
  const double n = mju_norm3(e);
  return n <= band ? 0.0 : 1.0 - band / n;
}

}  // namespace

void whole_body_com(const mjModel* m, const mjData* d, double com[3], double com_vel[3]) {
  mju_copy3(com, d->subtree_com);
  mju_zero3(com_vel);
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const double* cv = d->cvel + 6 * b;
    double r[3], v[3];
    mju_sub3(r, d->xipos + 3 * b, d->subtree_com + 3 * m->body_rootid[b]);
    mju_cross(v, cv, r);
    mju_addTo3(v, cv + 3);
    mju_addToScl3(com_vel, v, m->body_mass[b]);
    total += m->body_mass[b];
  }
  if (total > 0) mju_scl3(com_vel, com_vel, 1.0 / total);
}

void RootAssist::reset(const mjModel* m, const Robot& robot, const TrackerConfig& c, const TrackingReference& ref) {
  ref_ = &ref;
  c_ = c;
  const int jnt = m->body_jntadr[robot.root_body_id];
  root_qadr_ = m->jnt_qposadr[jnt];
  root_dadr_ = m->jnt_dofadr[jnt];
  mass_ = 0;
  for (int b = 1; b < m->nbody; ++b) mass_ += m->body_mass[b];
  // Whole-body inertia about the CoM at the first reference frame: Σ R I Rᵀ + m (|r|² E − r rᵀ).
  DataPtr d = make_data(m);
  mju_copy(d->qpos, ref.qpos_at(0), m->nq);
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  inertia_.fill(0);
  for (int b = 1; b < m->nbody; ++b) {
    double rot[9], tmp[9], ib[9] = {0};
    mju_copy(rot, d->ximat + 9 * b, 9);
    ib[0] = m->body_inertia[3 * b];
    ib[4] = m->body_inertia[3 * b + 1];
    ib[8] = m->body_inertia[3 * b + 2];
    mju_mulMatMat(tmp, rot, ib, 3, 3, 3);
    mju_mulMatMatT(ib, tmp, rot, 3, 3, 3);
    double r[3];
    mju_sub3(r, d->xipos + 3 * b, d->subtree_com);
    const double mb = m->body_mass[b], rr = mju_dot3(r, r);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) inertia_[3 * i + j] += ib[3 * i + j] + mb * ((i == j ? rr : 0.0) - r[i] * r[j]);
    }
  }
}

void RootAssist::update(const mjModel* m, const mjData* d, int i, AssistWrench& out) const {
  out = AssistWrench{};
  const double cap = c_.assist_budget * mass_ * kGravity;
  if (cap <= 0) return;
  double com[3], com_vel[3], f[3], dv[3];
  whole_body_com(m, d, com, com_vel);
  mju_sub3(f, ref_->com_at(i), com);
  mju_sub3(dv, ref_->com_vel_at(i), com_vel);
  const double pos_gain = beyond_band(f, c_.assist_deadband_m);
  mju_scl3(f, f, c_.com_kp * mass_ * pos_gain);
  mju_addToScl3(f, dv, c_.com_kd * mass_ * pos_gain);
  clip_norm(f, cap);

  const double* qr = ref_->qpos_at(i) + root_qadr_;
  const double* qs = d->qpos + root_qadr_;
  double qinv[4], qerr[4], rotvec[3], wr[3], ws[3], acc[3], tq[3];
  mju_negQuat(qinv, qs + 3);
  mju_mulQuat(qerr, qr + 3, qinv);
  mju_quat2Vel(rotvec, qerr, 1.0);
  root_omega_world(qr, ref_->qvel_at(i) + root_dadr_, wr);
  root_omega_world(qs, d->qvel + root_dadr_, ws);
  mju_sub3(acc, wr, ws);
  const double rot_gain = beyond_band(rotvec, c_.assist_deadband_rad);
  mju_scl3(acc, acc, c_.rot_kd * rot_gain);
  mju_addToScl3(acc, rotvec, c_.rot_kp * rot_gain);
  mju_mulMatVec(tq, inertia_.data(), acc, 3, 3);
  clip_norm(tq, cap * c_.assist_torque_arm_m);
  for (int k = 0; k < 3; ++k) {
    out.force[k] = f[k];
    out.torque[k] = tq[k];
  }
}

}  // namespace han::validator
