// Savitzky–Golay quadratic fit, with the window from a −3 dB cutoff (smoothing_fit.h).
#include "smoothing_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace han::validator {
namespace {

// Least-squares weights of a quadratic over the samples at offsets `lo`..`hi` from the evaluation point:
// rows 0, 1, 2 give the value, the first and the second derivative (in samples).
Eigen::Matrix3Xd quadratic_weights(int lo, int hi) {
  const int w = hi - lo + 1;
  Eigen::MatrixX3d a(w, 3);
  for (int k = 0; k < w; ++k) {
    const double u = lo + k;
    a.row(k) << 1.0, u, u * u;
  }
  Eigen::Matrix3Xd c = (a.transpose() * a).ldlt().solve(a.transpose());
  c.row(2) *= 2.0;  // d²/du² of c2·u²
  return c;
}

// Magnitude of the centred smoothing response at `f_norm` cycles per sample.
double response(int half, double f_norm) {
  const Eigen::Matrix3Xd c = quadratic_weights(-half, half);
  double h = 0;
  for (int k = -half; k <= half; ++k) h += c(0, k + half) * std::cos(2 * M_PI * f_norm * k);
  return std::abs(h);
}

}  // namespace

SmoothingFit::SmoothingFit(double rate_hz, double cutoff_hz) : rate_(rate_hz), cutoff_(0.5 * rate_hz) {
  if (!(cutoff_hz > 0) || cutoff_hz >= 0.5 * rate_hz) return;
  const double f = cutoff_hz / rate_hz;
  while (half_ < 200 && response(half_, f) > std::sqrt(0.5)) ++half_;
  // The −3 dB point of the chosen window, by bisection on its (monotone in the pass band) response.
  double lo = 0, hi = f;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (response(half_, mid) > std::sqrt(0.5) ? lo : hi) = mid;
  }
  cutoff_ = hi * rate_hz;
}

void SmoothingFit::fit(const std::vector<double>& y, std::vector<double>& value, std::vector<double>& d1,
                       std::vector<double>& d2) const {
  const int n = static_cast<int>(y.size());
  value.assign(y.size(), 0.0);
  d1.assign(y.size(), 0.0);
  d2.assign(y.size(), 0.0);
  if (n == 0) return;
  if (n < 3) {
    for (int i = 0; i < n; ++i) {
      value[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(i)];
      d1[static_cast<std::size_t>(i)] = n == 2 ? (y[1] - y[0]) * rate_ : 0.0;
    }
    return;
  }
  const int w = std::min(2 * half_ + 1, n);
  // One weight set per position of the evaluation point inside the window (only the ends differ).
  std::vector<Eigen::Matrix3Xd> weights;
  for (int s = 0; s < w; ++s) weights.push_back(quadratic_weights(-s, w - 1 - s));
  const int centre = w / 2;
  for (int i = 0; i < n; ++i) {
    const int first = std::clamp(i - centre, 0, n - w);
    const Eigen::Matrix3Xd& c = weights[static_cast<std::size_t>(i - first)];
    double v = 0, a = 0, b = 0;
    for (int k = 0; k < w; ++k) {
      const double yk = y[static_cast<std::size_t>(first + k)];
      v += c(0, k) * yk;
      a += c(1, k) * yk;
      b += c(2, k) * yk;
    }
    value[static_cast<std::size_t>(i)] = v;
    d1[static_cast<std::size_t>(i)] = a * rate_;
    d2[static_cast<std::size_t>(i)] = b * rate_ * rate_;
  }
}

}  // namespace han::validator
