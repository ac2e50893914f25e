// Non-negative least squares, Lawson & Hanson (1974, ch. 23): min ‖A x − b‖₂ subject to x ≥ 0.
// Debian's Eigen 3.4 has no NNLS module and no C++ QP solver is packaged (SPEC §5.2).
#pragma once

#include <Eigen/Dense>

namespace han::validator {

struct NnlsStatus {
  bool converged = false;    ///< KKT conditions met within tolerance before the iteration cap
  int iterations = 0;        ///< outer (active-set) iterations
  double residual_norm = 0;  ///< ‖A x − b‖₂ at return (solve); NaN for solve_normal
  double objective = 0;      ///< ½ xᵀGx − hᵀx at return (solve_normal); 0 for solve
};

/// A reusable solver: its vectors and matrices are kept between solves (only the QR of the passive
/// columns may reallocate when their count changes). Not shared between threads; deterministic.
class NnlsSolver {
 public:
  /// Solves into `x` (resized to A.cols()). `max_iterations` ≤ 0 means 3·A.cols(). `tolerance` is the
  /// dual-feasibility threshold relative to ‖Aᵀ b‖∞ (and absolute when that is 0).
  NnlsStatus solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   int max_iterations = 0, double tolerance = 1e-10);

  /// The same active-set method on the normal equations: min ½ xᵀGx − hᵀx, x ≥ 0, for a symmetric
  /// positive (semi)definite G (G = AᵀA + λI, h = Aᵀb gives regularised NNLS). The passive block is
  /// kept as a Cholesky factor updated one column at a time (O(k²) per added variable, a refactor only
  /// when variables leave), so it is several times faster than `solve` on the small dense problems of
  /// the contact fit, and it does not allocate once the workspace has grown. A column whose pivot is
  /// not positive (singular G) is left out, as `solve` does with a dependent column.
  NnlsStatus solve_normal(const Eigen::MatrixXd& G, const Eigen::VectorXd& h, Eigen::VectorXd& x,
                          int max_iterations = 0, double tolerance = 1e-10);

 private:
  void solve_passive(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);
  bool chol_append(const Eigen::MatrixXd& G, int t);  // extends L by passive variable t
  void chol_refactor(const Eigen::MatrixXd& G);       // L of the current passive set (drops bad pivots)
  void chol_solve(const Eigen::VectorXd& h);          // z_P = G_PP⁻¹ h_P, z = 0 elsewhere

  Eigen::VectorXd w_, z_, r_, zp_;
  Eigen::MatrixXd ap_;
  Eigen::VectorXi passive_;  // 1 when the variable is in the passive (free) set
  Eigen::VectorXi pidx_;     // passive indices, first np_ entries
  int np_ = 0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::MatrixXd l_;        // lower Cholesky factor of G_PP, passive order
  Eigen::VectorXd y_;
};

/// Convenience: a fresh solver.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, NnlsStatus* status = nullptr);

}  // namespace han::validator
