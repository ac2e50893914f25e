#include "zoo_ik.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace han::validator::zoo {
namespace {

constexpr int kMaxIterations = 200;
constexpr double kTolerance = 1e-7;   // m or rad, per task row
constexpr double kDamping = 1e-4;

int root_qpos_adr(const ZooBody& b) {
  const mjModel* m = b.robot->model.get();
  return m->jnt_qposadr[m->body_jntadr[b.robot->root_body_id]];
}

// World-frame rotation vector taking `from` to `to`.
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& to, const Eigen::Quaterniond& from) {
  Eigen::Quaterniond q = to * from.conjugate();
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

Eigen::Quaterniond body_quat(const mjData* d, int body) {
  const mjtNum* q = d->xquat + 4 * body;
  return {q[0], q[1], q[2], q[3]};
}

}  // namespace

WholeBodyIk::WholeBodyIk(const ZooBody& body) : body_(body), d_(make_data(body.robot->model.get())) {
  const int nv = body.robot->model->nv;
  jacp_.resize(3 * nv);
  jacr_.resize(3 * nv);
}

std::vector<double> initial_qpos(const ZooBody& body, const PoseTargets& t) {
  const mjModel* m = body.robot->model.get();
  std::vector<double> q(m->qpos0, m->qpos0 + m->nq);
  const int adr = root_qpos_adr(body);
  q[adr + 0] = t.com_xy.x();
  q[adr + 1] = t.com_xy.y();
  q[adr + 2] = t.root_z;
  q[adr + 3] = t.root_rot.w();
  q[adr + 4] = t.root_rot.x();
  q[adr + 5] = t.root_rot.y();
  q[adr + 6] = t.root_rot.z();
  for (std::size_t j = 0; j < t.joints.size(); ++j) q[body.robot->joint_qpos_adr[j]] = t.joints[j];
  return q;
}

void WholeBodyIk::forward(const std::vector<double>& qpos) {
  const mjModel* m = body_.robot->model.get();
  mju_copy(d_->qpos, qpos.data(), m->nq);
  mj_kinematics(m, d_.get());
  mj_comPos(m, d_.get());
}

Eigen::Vector3d WholeBodyIk::com(const std::vector<double>& qpos) {
  forward(qpos);
  const mjtNum* c = d_->subtree_com + 3 * body_.robot->root_body_id;
  return {c[0], c[1], c[2]};
}

double WholeBodyIk::residual(const PoseTargets& t, Eigen::VectorXd& e) {
  e.resize(18);
  for (int f = 0; f < 2; ++f) {
    const int b = body_.feet[f].body;
    const mjtNum* p = d_->xpos + 3 * b;
    e.segment<3>(6 * f) = t.foot_pos[f] - Eigen::Vector3d(p[0], p[1], p[2]);
    e.segment<3>(6 * f + 3) = rotation_error(t.foot_rot[f], body_quat(d_.get(), b));
  }
  const int root = body_.robot->root_body_id;
  const mjtNum* c = d_->subtree_com + 3 * root;
  e(12) = t.com_xy.x() - c[0];
  e(13) = t.com_xy.y() - c[1];
  e(14) = t.root_z - d_->xpos[3 * root + 2];
  e.segment<3>(15) = rotation_error(t.root_rot, body_quat(d_.get(), root));
  return e.cwiseAbs().maxCoeff();
}

void WholeBodyIk::jacobian(Eigen::MatrixXd& J) {
  const mjModel* m = body_.robot->model.get();
  const int nv = m->nv;
  const auto& dofs = body_.ik_dofs;
  J.setZero(18, static_cast<Eigen::Index>(dofs.size()));
  auto copy_rows = [&](const std::vector<double>& src, int src_row, int dst_row, int rows) {
    for (int r = 0; r < rows; ++r) {
      for (std::size_t k = 0; k < dofs.size(); ++k) J(dst_row + r, k) = src[(src_row + r) * nv + dofs[k]];
    }
  };
  for (int f = 0; f < 2; ++f) {
    mj_jacBody(m, d_.get(), jacp_.data(), jacr_.data(), body_.feet[f].body);
    copy_rows(jacp_, 0, 6 * f, 3);
    copy_rows(jacr_, 0, 6 * f + 3, 3);
  }
  const int root = body_.robot->root_body_id;
  mj_jacSubtreeCom(m, d_.get(), jacp_.data(), root);
  copy_rows(jacp_, 0, 12, 2);
  mj_jacBody(m, d_.get(), jacp_.data(), jacr_.data(), root);
  copy_rows(jacp_, 2, 14, 1);
  copy_rows(jacr_, 0, 15, 3);
}

Status WholeBodyIk::solve(const PoseTargets& t, std::vector<double>& qpos) {
  const mjModel* m = body_.robot->model.get();
  for (std::size_t j = 0; j < t.joints.size(); ++j) {
    const int adr = body_.robot->joint_qpos_adr[j];
    const bool solved = std::find(body_.ik_dofs.begin(), body_.ik_dofs.end(),
                                  body_.robot->joint_dof_adr[j]) != body_.ik_dofs.end();
    if (!solved) qpos[adr] = t.joints[j];
  }
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  std::vector<double> dq(m->nv, 0.0);
  for (int it = 0; it < kMaxIterations; ++it) {
    forward(qpos);
    if (residual(t, e) < kTolerance) return ok_status();
    jacobian(J);
    const Eigen::MatrixXd JJt = J * J.transpose() + kDamping * kDamping * Eigen::MatrixXd::Identity(18, 18);
    const Eigen::VectorXd step = J.transpose() * JJt.partialPivLu().solve(e);
    std::fill(dq.begin(), dq.end(), 0.0);
    for (std::size_t k = 0; k < body_.ik_dofs.size(); ++k) dq[body_.ik_dofs[k]] = step(static_cast<Eigen::Index>(k));
    mj_integratePos(m, qpos.data(), dq.data(), 1.0);
  }
  return make_error("zoo_ik_failed", "whole-body IK did not converge (residual " + std::to_string(e.cwiseAbs().maxCoeff()) + ")");
}

}  // namespace han::validator::zoo
