// Lawson–Hanson active-set NNLS (Solving Least Squares Problems, 1974, Algorithm NNLS, ch. 23).
#include "nnls.h"

#include <algorithm>
#include <cmath>

namespace han::validator {

// z = argmin ‖A_P z_P − b‖ with z = 0 outside P (least squares on the passive columns).
void NnlsSolver::solve_passive(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  z_.setZero();
  if (np_ == 0) return;
  for (int k = 0; k < np_; ++k) ap_.col(k) = A.col(pidx_[k]);
  qr_.compute(ap_.leftCols(np_));
  zp_ = qr_.solve(b);
  for (int k = 0; k < np_; ++k) z_[pidx_[k]] = zp_[k];
}

NnlsStatus NnlsSolver::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                             int max_iterations, double tolerance) {
  const int n = static_cast<int>(A.cols());
  NnlsStatus st;
  x.setZero(n);
  w_.resize(n);
  z_.resize(n);
  passive_.setZero(n);
  pidx_.resize(n);
  ap_.resize(A.rows(), n);
  np_ = 0;
  const int cap = max_iterations > 0 ? max_iterations : 3 * std::max(n, 1);
  r_ = b;
  w_.noalias() = A.transpose() * r_;
  const double tol = tolerance * std::max(1.0, n > 0 ? w_.cwiseAbs().maxCoeff() : 0.0);
  while (st.iterations < cap) {
    // The most violated dual: the zero variable whose gradient most wants it positive.
    int t = -1;
    double best = tol;
    for (int j = 0; j < n; ++j)
      if (!passive_[j] && w_[j] > best) best = w_[j], t = j;
    if (t < 0) {
      st.converged = true;
      break;
    }
    ++st.iterations;
    passive_[t] = 1;
    pidx_[np_++] = t;
    solve_passive(A, b);
    if (z_[t] <= 0) {  // numerically dependent column: leave it out (it cannot help)
      passive_[t] = 0;
      --np_;
      w_[t] = 0;
      continue;
    }
    // Inner loop: step back towards feasibility until every passive z is positive.
    for (int inner = 0; inner < n + 1; ++inner) {
      int blocking = -1;
      double alpha = 1.0;
      for (int k = 0; k < np_; ++k) {
        const int j = pidx_[k];
        if (z_[j] > 0) continue;
        const double a = x[j] / (x[j] - z_[j]);
        if (blocking < 0 || a < alpha) alpha = a, blocking = j;
      }
      if (blocking < 0) break;
      x += alpha * (z_ - x);
      x[blocking] = 0;
      int keep = 0;
      for (int k = 0; k < np_; ++k) {
        const int j = pidx_[k];
        if (x[j] <= 0) {
          x[j] = 0;
          passive_[j] = 0;
        } else {
          pidx_[keep++] = j;
        }
      }
      np_ = keep;
      solve_passive(A, b);
    }
    for (int k = 0; k < np_; ++k) x[pidx_[k]] = std::max(0.0, z_[pidx_[k]]);
    r_ = b;
    r_.noalias() -= A * x;
    w_.noalias() = A.transpose() * r_;
  }
  r_ = b;
  r_.noalias() -= A * x;
  st.residual_norm = r_.norm();
  return st;
}

Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, NnlsStatus* status) {
  NnlsSolver s;
  Eigen::VectorXd x;
  const NnlsStatus st = s.solve(A, b, x);
  if (status) *status = st;
  return x;
}

}  // namespace han::validator
