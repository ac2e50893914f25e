// Contact-consistent inverse dynamics for one state (SPEC §5.1 stage 1; also the tracker's feedforward).
//
// 1. The generalized force the motion needs, without MuJoCo's soft contacts:
//      τ = M(q)·qacc + c(q, qvel) − qfrc_passive        (M includes armature; c = Coriolis + gravity)
//    computed with mj_kinematics, mj_comPos, mj_crb, mj_comVel, mj_passive, mj_rne — never
//    mj_inverse, whose soft-contact forces are unusable on real references (SPEC §5.2). Frictionloss is
//    not modelled; tendon passive forces neither (tendon velocities are not computed: the G1 has none).
// 2. Contact forces at the active points inside linearised friction pyramids: f_i = Σ_k c_ik d_k with
//    d_k = ẑ + μ·(cos θ_k, sin θ_k, 0), θ_k = 2πk/E, c ≥ 0 (flat floor at z = 0, normal +z). The
//    coefficients minimise ‖W (J_baseᵀ f − τ_base)‖² + λ‖c‖² by NNLS (W scales the torque rows by
//    1/torque_length_m; λ = regularization spreads the load over the points so the solution is unique),
//    solved in normal-equation form (NnlsSolver::solve_normal).
// 3. Residual base wrench r = τ_base − J_baseᵀ f (free-joint dofs: force in world frame, N; torque in the
//    root's local frame about its origin, N·m); implied actuator torques τ_joints = τ − Jᵀ f on the
//    joint dofs.
// With no active contact, r = τ_base: zero for ballistic (free-fall) motion, the whole gravity wrench for
// a root that hovers.
//
// Thread-compatible: one ContactDynamics per thread; the caller owns the mjData. Deterministic. After
// the first solve of a given contact count, solves do not allocate.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "contacts.h"
#include "han/validator/stage1.h"
#include "nnls.h"
#include "resample.h"

namespace han::validator {

struct ContactDynamicsResult {
  std::array<double, 6> residual{};  ///< base wrench not produced by the contacts (force N, torque N·m)
  double residual_force_n = 0;       ///< ‖residual[0:3]‖
  double residual_torque_nm = 0;     ///< ‖residual[3:6]‖
  std::array<double, 6> base_needed{};  ///< τ_base, what the base dofs need
  std::vector<double> qfrc_needed;   ///< τ (nv)
  std::vector<double> joint_torque;  ///< τ_joints per layout joint (motion order)
  std::vector<double> contact_force; ///< 3 per active point (world frame, N), in `active` order
  double normal_force_n = 0;         ///< Σ f_z
  bool nnls_converged = true;
};

class ContactDynamics {
 public:
  ContactDynamics(const mjModel* m, QposLayout layout, ContactDynamicsConfig config = {});

  /// Computes everything above for one state. `d` is scratch (its kinematics are overwritten);
  /// `active` are the contact points in contact. The returned reference stays valid until the next solve.
  const ContactDynamicsResult& solve(mjData* d, const double* qpos, const double* qvel, const double* qacc,
                                     std::span<const ContactPoint> active);

  const QposLayout& layout() const { return layout_; }
  const ContactDynamicsConfig& config() const { return config_; }

 private:
  void needed_force(mjData* d, const double* qpos, const double* qvel, const double* qacc);
  void fit_contacts(mjData* d, std::span<const ContactPoint> active);

  const mjModel* m_;
  QposLayout layout_;
  ContactDynamicsConfig config_;
  ContactDynamicsResult out_;
  std::vector<double> jacp_;   // 3 × nv per point
  std::vector<double> tmp_nv_;
  Eigen::MatrixXd a_;          // weighted fit matrix 6 × (E · points)
  Eigen::MatrixXd g_;          // aᵀa + λ·scale·I
  Eigen::VectorXd b_, h_, coef_;
  Eigen::MatrixXd edges_;      // 3 × E
  NnlsSolver nnls_;
};

}  // namespace han::validator
