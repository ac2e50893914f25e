#include "zoo_preview.h"

#include <algorithm>
#include <cmath>

namespace han::validator::zoo {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

constexpr double kErrorWeight = 1.0;
constexpr double kJerkWeight = 1e-6;

// Discrete algebraic Riccati equation by fixed-point iteration (a 4×4 problem; converges in a few
// thousand iterations at the control rates used here).
Mat4 solve_dare(const Mat4& A, const Vec4& B, const Mat4& Q, double R) {
  Mat4 P = Q;
  for (int it = 0; it < 200000; ++it) {
    const double s = R + B.dot(P * B);
    const Mat4 next = Q + A.transpose() * P * A - (A.transpose() * P * B) * (B.transpose() * P * A) / s;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (change <= 1e-12 * P.cwiseAbs().maxCoeff()) break;
  }
  return P;
}

}  // namespace

ZmpPreview::ZmpPreview(double dt, double com_height, double preview_s, double gravity)
    : dt_(dt), height_(com_height), gravity_(gravity) {
  A_ << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  B_ << dt * dt * dt / 6, dt * dt / 2, dt;
  C_ << 1, 0, -com_height / gravity;
  // Augmented with the tracking error: state [e; x] (Kajita 2003, eqs. 13–17).
  Mat4 At = Mat4::Zero();
  At(0, 0) = 1;
  At.block<1, 3>(0, 1) = C_ * A_;
  At.block<3, 3>(1, 1) = A_;
  Vec4 Bt;
  Bt(0) = C_ * B_;
  Bt.tail<3>() = B_;
  Mat4 Q = Mat4::Zero();
  Q(0, 0) = kErrorWeight;
  const Mat4 P = solve_dare(At, Bt, Q, kJerkWeight);
  const double s = kJerkWeight + Bt.dot(P * Bt);
  const Eigen::RowVector4d K = (Bt.transpose() * P * At) / s;
  gi_ = K(0);
  gx_ = K.tail<3>();
  const Mat4 Ac = At - Bt * K;
  const Vec4 I1 = Vec4::UnitX();
  Vec4 X = -Ac.transpose() * P * I1;
  const int n = static_cast<int>(std::lround(preview_s / dt));
  gd_.resize(n);
  gd_[0] = -gi_;
  for (int j = 1; j < n; ++j) {
    gd_[j] = Bt.dot(X) / s;
    X = Ac.transpose() * X;
  }
}

std::vector<Eigen::Vector2d> ZmpPreview::com_trajectory(const std::vector<Eigen::Vector2d>& ref) const {
  const auto n = static_cast<long>(ref.size());
  const auto at = [&](long k) { return ref[static_cast<std::size_t>(std::min(k, n - 1))]; };
  std::vector<Eigen::Vector2d> com(ref.size());
  for (int axis = 0; axis < 2; ++axis) {
    // Work relative to the initial ZMP: at rest above it the shifted system is at its origin.
    const double origin = ref.front()(axis);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double error_sum = 0;
    for (long k = 0; k < n; ++k) {
      com[static_cast<std::size_t>(k)](axis) = x(0) + origin;
      error_sum += C_ * x - (at(k)(axis) - origin);
      double u = -gi_ * error_sum - gx_ * x;
      for (std::size_t j = 0; j < gd_.size(); ++j) {
        u -= gd_[j] * (at(k + 1 + static_cast<long>(j))(axis) - origin);
      }
      x = A_ * x + B_ * u;
    }
  }
  return com;
}

}  // namespace han::validator::zoo
