// Contact-consistent inverse dynamics for one state (see contact_dynamics.h).
#include "contact_dynamics.h"

#include <algorithm>
#include <cmath>

namespace han::validator {

ContactDynamics::ContactDynamics(const mjModel* m, QposLayout layout, ContactDynamicsConfig config)
    : m_(m), layout_(std::move(layout)), config_(config) {
  config_.pyramid_edges = std::max(3, config_.pyramid_edges);
  edges_.resize(3, config_.pyramid_edges);
  for (int e = 0; e < config_.pyramid_edges; ++e) {
    const double th = 2.0 * M_PI * e / config_.pyramid_edges;
    edges_.col(e) << config_.friction * std::cos(th), config_.friction * std::sin(th), 1.0;
  }
  out_.qfrc_needed.assign(static_cast<std::size_t>(m->nv), 0.0);
  out_.joint_torque.assign(layout_.joint_dof_adr.size(), 0.0);
  tmp_nv_.assign(static_cast<std::size_t>(m->nv), 0.0);
}

// τ = M·qacc + bias − passive, from MuJoCo's pipeline pieces (no collision, no constraint solver).
void ContactDynamics::needed_force(mjData* d, const double* qpos, const double* qvel, const double* qacc) {
  const int nq = m_->nq, nv = m_->nv;
  std::copy(qpos, qpos + nq, d->qpos);
  std::copy(qvel, qvel + nv, d->qvel);
  std::copy(qacc, qacc + nv, d->qacc);
  mj_kinematics(m_, d);
  mj_comPos(m_, d);
  mj_crb(m_, d);
  mj_comVel(m_, d);
  mj_passive(m_, d);
  mj_rne(m_, d, 0, d->qfrc_bias);
  mj_mulM(m_, d, tmp_nv_.data(), d->qacc);
  for (int i = 0; i < nv; ++i)
    out_.qfrc_needed[static_cast<std::size_t>(i)] = tmp_nv_[static_cast<std::size_t>(i)] + d->qfrc_bias[i] - d->qfrc_passive[i];
}

// NNLS over pyramid-edge coefficients for the base rows (see the header), then residual and torques.
void ContactDynamics::fit_contacts(mjData* d, std::span<const ContactPoint> active) {
  const int nv = m_->nv, np = static_cast<int>(active.size()), ne = config_.pyramid_edges;
  const int base = layout_.root_dof_adr;
  const std::size_t jac_size = static_cast<std::size_t>(3 * nv);
  if (jacp_.size() < jac_size * static_cast<std::size_t>(np)) jacp_.resize(jac_size * static_cast<std::size_t>(np));
  out_.contact_force.assign(static_cast<std::size_t>(3 * np), 0.0);
  for (int i = 0; i < 6; ++i) out_.base_needed[static_cast<std::size_t>(i)] = out_.qfrc_needed[static_cast<std::size_t>(base + i)];
  out_.nnls_converged = true;
  if (np > 0) {
    const int cols = ne * np;
    a_.resize(6, cols);
    b_.resize(6);
    const double w_torque = 1.0 / config_.torque_length_m;
    for (int k = 0; k < np; ++k) {
      const auto p = contact_world_sole(d, active[static_cast<std::size_t>(k)]);
      double* J = jacp_.data() + jac_size * static_cast<std::size_t>(k);
      mj_jac(m_, d, J, nullptr, p.data(), active[static_cast<std::size_t>(k)].body);
      for (int r = 0; r < 6; ++r)
        for (int e = 0; e < ne; ++e) {
          double v = 0;
          for (int c = 0; c < 3; ++c) v += J[c * nv + base + r] * edges_(c, e);
          a_(r, k * ne + e) = r < 3 ? v : v * w_torque;
        }
    }
    for (int r = 0; r < 6; ++r) b_[r] = r < 3 ? out_.base_needed[static_cast<std::size_t>(r)] : out_.base_needed[static_cast<std::size_t>(r)] * w_torque;
    const double scale = a_.squaredNorm() / cols;
    g_.resize(cols, cols);
    g_.noalias() = a_.transpose() * a_;
    g_.diagonal().array() += config_.regularization * scale;
    h_.resize(cols);
    h_.noalias() = a_.transpose() * b_;
    out_.nnls_converged = nnls_.solve_normal(g_, h_, coef_).converged;
    for (int k = 0; k < np; ++k)
      for (int e = 0; e < ne; ++e)
        for (int c = 0; c < 3; ++c) out_.contact_force[static_cast<std::size_t>(3 * k + c)] += coef_[k * ne + e] * edges_(c, e);
  }
  // Jᵀ f over all dofs, then split into the base residual and the joint torques.
  std::fill(tmp_nv_.begin(), tmp_nv_.end(), 0.0);
  out_.normal_force_n = 0;
  for (int k = 0; k < np; ++k) {
    const double* J = jacp_.data() + jac_size * static_cast<std::size_t>(k);
    const double* f = out_.contact_force.data() + 3 * k;
    out_.normal_force_n += f[2];
    for (int i = 0; i < nv; ++i) tmp_nv_[static_cast<std::size_t>(i)] += J[i] * f[0] + J[nv + i] * f[1] + J[2 * nv + i] * f[2];
  }
  for (int i = 0; i < 6; ++i)
    out_.residual[static_cast<std::size_t>(i)] = out_.base_needed[static_cast<std::size_t>(i)] - tmp_nv_[static_cast<std::size_t>(base + i)];
  const auto& r = out_.residual;
  out_.residual_force_n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  out_.residual_torque_nm = std::sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]);
  for (std::size_t j = 0; j < layout_.joint_dof_adr.size(); ++j) {
    const auto dof = static_cast<std::size_t>(layout_.joint_dof_adr[j]);
    out_.joint_torque[j] = out_.qfrc_needed[dof] - tmp_nv_[dof];
  }
}

const ContactDynamicsResult& ContactDynamics::solve(mjData* d, const double* qpos, const double* qvel,
                                                    const double* qacc, std::span<const ContactPoint> active) {
  needed_force(d, qpos, qvel, qacc);
  fit_contacts(d, active);
  return out_;
}

}  // namespace han::validator
