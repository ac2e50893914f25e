// Not-a-knot cubic splines through a motion's frames (uniform spacing 1/fps), see resample.h.
#include <algorithm>
#include <cmath>

#include "resample.h"

namespace han::validator {
namespace {

// Frame values, channel-major within a frame: root pos (3), quat wxyz (4), joints. Quaternions are
// sign-aligned to the previous frame so the component spline never crosses the q / −q cut.
std::vector<double> frame_values(const Motion& motion, int channels) {
  std::vector<double> y(motion.frames.size() * static_cast<std::size_t>(channels));
  std::array<double, 4> prev{1, 0, 0, 0};
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const MotionFrame& f = motion.frames[i];
    double* row = y.data() + i * static_cast<std::size_t>(channels);
    std::copy(f.root_pos.begin(), f.root_pos.end(), row);
    std::array<double, 4> q = f.root_quat_wxyz;
    const double dot = q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3];
    if (i > 0 && dot < 0)
      for (double& c : q) c = -c;
    prev = q;
    std::copy(q.begin(), q.end(), row + 3);
    std::copy(f.joints.begin(), f.joints.end(), row + 7);
  }
  return y;
}

// Second derivatives M of the not-a-knot spline, all channels at once. With uniform spacing the interior
// equations M_{i−1} + 4M_i + M_{i+1} = 6Δ²y_i/h² and the not-a-knot ends (M_0 = 2M_1 − M_2, and the
// mirror) reduce to a tridiagonal system in M_1…M_{n−2}, solved by the Thomas algorithm.
std::vector<double> second_derivatives(const std::vector<double>& y, int n, int channels, double h) {
  std::vector<double> m2(y.size(), 0.0);
  if (n < 3) return m2;
  const int k = n - 2;
  auto Y = [&](int i, int c) { return y[static_cast<std::size_t>(i) * channels + c]; };
  auto M = [&](int i, int c) -> double& { return m2[static_cast<std::size_t>(i) * channels + c]; };
  std::vector<double> cp(static_cast<std::size_t>(k), 0.0);
  for (int r = 0; r < k; ++r) {  // forward sweep; the rhs is stored in M(r+1, ·)
    const int i = r + 1;
    const bool first = r == 0, last = r == k - 1;
    const double sub = (first || last) ? 0.0 : 1.0;
    const double diag = (first || last) ? 6.0 : 4.0;
    const double sup = (first || last) ? 0.0 : 1.0;
    const double denom = diag - sub * (r > 0 ? cp[static_cast<std::size_t>(r - 1)] : 0.0);
    cp[static_cast<std::size_t>(r)] = sup / denom;
    for (int c = 0; c < channels; ++c) {
      const double rhs = 6.0 * (Y(i - 1, c) - 2 * Y(i, c) + Y(i + 1, c)) / (h * h);
      M(i, c) = (rhs - sub * (r > 0 ? M(i - 1, c) : 0.0)) / denom;
    }
  }
  for (int r = k - 2; r >= 0; --r)
    for (int c = 0; c < channels; ++c) M(r + 1, c) -= cp[static_cast<std::size_t>(r)] * M(r + 2, c);
  for (int c = 0; c < channels; ++c) {
    M(0, c) = k >= 2 ? 2 * M(1, c) - M(2, c) : M(1, c);
    M(n - 1, c) = k >= 2 ? 2 * M(n - 2, c) - M(n - 3, c) : M(n - 2, c);
  }
  return m2;
}

}  // namespace

MotionSpline::MotionSpline(const Motion& motion, QposLayout layout)
    : layout_(std::move(layout)),
      fps_(motion.fps),
      duration_(motion.duration_s()),
      frames_(static_cast<int>(motion.frames.size())),
      channels_(7 + motion.joint_count) {
  y_ = frame_values(motion, channels_);
  m2_ = second_derivatives(y_, frames_, channels_, 1.0 / fps_);
}

void MotionSpline::eval_qpos(double t, double* qpos) const {
  std::copy(layout_.qpos0.begin(), layout_.qpos0.end(), qpos);
  const double s = std::clamp(t, 0.0, duration_) * fps_;
  const int i = std::min(static_cast<int>(std::floor(s)), frames_ - 2);
  const double u = s - i, w = 1.0 - u, h = 1.0 / fps_;
  const double a = h * h / 6.0 * (w * w * w - w), b = h * h / 6.0 * (u * u * u - u);
  const double* y0 = y_.data() + static_cast<std::size_t>(i) * channels_;
  const double* y1 = y0 + channels_;
  const double* m0 = m2_.data() + static_cast<std::size_t>(i) * channels_;
  const double* m1 = m0 + channels_;
  auto value = [&](int c) { return w * y0[c] + u * y1[c] + a * m0[c] + b * m1[c]; };
  for (int c = 0; c < 3; ++c) qpos[layout_.root_qpos_adr + c] = value(c);
  double q[4], n2 = 0;
  for (int c = 0; c < 4; ++c) {
    q[c] = value(3 + c);
    n2 += q[c] * q[c];
  }
  const double n = std::sqrt(n2);
  for (int c = 0; c < 4; ++c) qpos[layout_.root_qpos_adr + 3 + c] = q[c] / n;
  for (std::size_t j = 0; j < layout_.joint_qpos_adr.size(); ++j)
    qpos[layout_.joint_qpos_adr[j]] = value(7 + static_cast<int>(j));
}

}  // namespace han::validator
