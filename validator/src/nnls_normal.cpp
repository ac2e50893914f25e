// Lawson–Hanson NNLS in normal-equation form with an incrementally updated Cholesky factor (nnls.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "nnls.h"

namespace han::validator {

bool NnlsSolver::chol_append(const Eigen::MatrixXd& G, int t) {
  const int k = np_;
  // Row k of L: L_k,0..k-1 = L⁻¹ G_P,t, L_kk = sqrt(G_tt − ‖row‖²).
  double d = G(t, t);
  for (int i = 0; i < k; ++i) {
    double v = G(pidx_[i], t);
    for (int j = 0; j < i; ++j) v -= l_(i, j) * l_(k, j);
    v /= l_(i, i);
    l_(k, i) = v;
    d -= v * v;
  }
  if (!(d > 1e-14 * std::max(1.0, std::abs(G(t, t))))) return false;
  l_(k, k) = std::sqrt(d);
  return true;
}

void NnlsSolver::chol_refactor(const Eigen::MatrixXd& G) {
  const int n = np_;
  np_ = 0;
  for (int k = 0; k < n; ++k) {
    const int t = pidx_[k];
    if (chol_append(G, t)) {
      pidx_[np_++] = t;
    } else {
      passive_[t] = 0;
    }
  }
}

void NnlsSolver::chol_solve(const Eigen::VectorXd& h) {
  z_.setZero();
  for (int i = 0; i < np_; ++i) {  // L y = h_P
    double v = h[pidx_[i]];
    for (int j = 0; j < i; ++j) v -= l_(i, j) * y_[j];
    y_[i] = v / l_(i, i);
  }
  for (int i = np_ - 1; i >= 0; --i) {  // Lᵀ z_P = y
    double v = y_[i];
    for (int j = i + 1; j < np_; ++j) v -= l_(j, i) * z_[pidx_[j]];
    z_[pidx_[i]] = v / l_(i, i);
  }
}

NnlsStatus NnlsSolver::solve_normal(const Eigen::MatrixXd& G, const Eigen::VectorXd& h, Eigen::VectorXd& x,
                                    int max_iterations, double tolerance) {
  const int n = static_cast<int>(G.cols());
  NnlsStatus st;
  st.residual_norm = std::numeric_limits<double>::quiet_NaN();
  x.setZero(n);
  if (w_.size() < n) {
    w_.resize(n);
    z_.resize(n);
    y_.resize(n);
    passive_.resize(n);
    pidx_.resize(n);
    l_.resize(n, n);
  }
  z_.head(n).setZero();
  passive_.head(n).setZero();
  np_ = 0;
  const int cap = max_iterations > 0 ? max_iterations : 3 * std::max(n, 1);
  for (int j = 0; j < n; ++j) w_[j] = h[j];
  const double tol = tolerance * std::max(1.0, n > 0 ? h.cwiseAbs().maxCoeff() : 0.0);
  while (st.iterations < cap) {
    int t = -1;
    double best = tol;
    for (int j = 0; j < n; ++j)
      if (!passive_[j] && w_[j] > best) best = w_[j], t = j;
    if (t < 0) {
      st.converged = true;
      break;
    }
    ++st.iterations;
    if (!chol_append(G, t)) {  // singular direction: it cannot lower the objective further
      w_[t] = 0;
      continue;
    }
    passive_[t] = 1;
    pidx_[np_++] = t;
    chol_solve(h);
    if (z_[t] <= 0) {
      passive_[t] = 0;
      --np_;
      w_[t] = 0;
      continue;
    }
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
      for (int k = 0; k < np_; ++k) {
        const int j = pidx_[k];
        x[j] += alpha * (z_[j] - x[j]);
      }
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
      chol_refactor(G);
      chol_solve(h);
    }
    for (int k = 0; k < np_; ++k) x[pidx_[k]] = std::max(0.0, z_[pidx_[k]]);
    // The dual, G symmetric; only the variables outside the passive set are read before the next update.
    for (int j = 0; j < n; ++j)
      if (!passive_[j]) w_[j] = h[j] - G.col(j).dot(x);
  }
  for (int j = 0; j < n; ++j) st.objective += x[j] * (0.5 * G.col(j).dot(x) - h[j]);
  return st;
}

}  // namespace han::validator
