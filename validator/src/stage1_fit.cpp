// Stage 1's smoothing fit of the reference (stage1_internal.h): every channel through one
// Savitzky–Golay quadratic with the configured cutoff, the speeds and accelerations the kinematic checks
// read, the distance of each raw root position from the fit (a teleport is a step the fit cannot follow),
// and the smoothed motion the inverse dynamics run on.
#include <algorithm>
#include <cmath>

#include "smoothing_fit.h"
#include "stage1_internal.h"

namespace han::validator::stage1 {
namespace {

struct Channel {
  std::vector<double> raw, value, d1, d2;
};

Channel fit_channel(const SmoothingFit& fit, std::vector<double> raw) {
  Channel c;
  c.raw = std::move(raw);
  fit.fit(c.raw, c.value, c.d1, c.d2);
  return c;
}

template <typename Get>
std::vector<double> column(const Motion& m, Get get) {
  std::vector<double> v;
  v.reserve(m.frames.size());
  for (const MotionFrame& f : m.frames) v.push_back(get(f));
  return v;
}

// Quaternion components sign-aligned frame to frame (q and −q are the same rotation; the fit must not see
// a jump between them).
std::vector<std::array<double, 4>> aligned_quats(const Motion& m) {
  std::vector<std::array<double, 4>> q;
  for (const MotionFrame& f : m.frames) {
    auto c = f.root_quat_wxyz;
    if (!q.empty()) {
      const auto& p = q.back();
      if (p[0] * c[0] + p[1] * c[1] + p[2] * c[2] + p[3] * c[3] < 0)
        for (double& x : c) x = -x;
    }
    q.push_back(c);
  }
  return q;
}

}  // namespace

FittedMotion fit_motion(const Motion& m, double cutoff_hz) {
  const SmoothingFit fit(m.fps, cutoff_hz);
  FittedMotion out;
  out.cutoff_hz = fit.cutoff_hz();
  out.half_width = fit.half_width();
  out.joints = static_cast<int>(m.joint_count);
  const std::size_t n = m.frames.size(), nj = static_cast<std::size_t>(m.joint_count);
  out.smoothed = m;
  out.joint_speed.assign(n * nj, 0.0);
  out.joint_acc.assign(n * nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j) {
    const Channel c = fit_channel(fit, column(m, [j](const MotionFrame& f) { return f.joints[j]; }));
    for (std::size_t i = 0; i < n; ++i) {
      out.smoothed.frames[i].joints[j] = c.value[i];
      out.joint_speed[i * nj + j] = std::abs(c.d1[i]);
      out.joint_acc[i * nj + j] = std::abs(c.d2[i]);
    }
  }
  out.root_speed.assign(n, 0.0);
  out.root_acc.assign(n, 0.0);
  out.root_jump.assign(n, 0.0);
  std::vector<double> v2(n, 0.0), a2(n, 0.0), e2(n, 0.0);
  for (std::size_t k = 0; k < 3; ++k) {
    const Channel c = fit_channel(fit, column(m, [k](const MotionFrame& f) { return f.root_pos[k]; }));
    for (std::size_t i = 0; i < n; ++i) {
      out.smoothed.frames[i].root_pos[k] = c.value[i];
      v2[i] += c.d1[i] * c.d1[i];
      a2[i] += c.d2[i] * c.d2[i];
      e2[i] += (c.raw[i] - c.value[i]) * (c.raw[i] - c.value[i]);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.root_speed[i] = std::sqrt(v2[i]);
    out.root_acc[i] = std::sqrt(a2[i]);
    out.root_jump[i] = std::sqrt(e2[i]);
  }
  fit_rotation(fit, m, out);
  return out;
}

// The root rotation: the four components fitted, the value renormalised, ω = 2·q̇ (its part orthogonal
// to q, divided by |q|²: the fitted quaternion is not exactly unit).
void fit_rotation(const SmoothingFit& fit, const Motion& m, FittedMotion& out) {
  const auto q = aligned_quats(m);
  const std::size_t n = q.size();
  std::array<Channel, 4> c;
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<double> raw(n);
    for (std::size_t i = 0; i < n; ++i) raw[i] = q[i][k];
    c[k] = fit_channel(fit, std::move(raw));
  }
  out.root_angular_speed.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double qq = 0, qd = 0, dd = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      qq += c[k].value[i] * c[k].value[i];
      qd += c[k].value[i] * c[k].d1[i];
      dd += c[k].d1[i] * c[k].d1[i];
    }
    const double norm = std::sqrt(qq);
    auto& w = out.smoothed.frames[i].root_quat_wxyz;
    for (std::size_t k = 0; k < 4; ++k) w[k] = norm > 0 ? c[k].value[i] / norm : q[i][k];
    out.root_angular_speed[i] = qq > 0 ? 2.0 * std::sqrt(std::max(0.0, dd - qd * qd / qq) / qq) : 0.0;
  }
}

std::pair<double, int> persistent_peak(const std::vector<double>& x, std::size_t stride, std::size_t offset, int run) {
  const std::size_t n = stride > 0 ? x.size() / stride : 0;
  const std::size_t r = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(run, 1)), 1, std::max<std::size_t>(n, 1));
  double best = -INFINITY;
  int at = 0;
  for (std::size_t i = 0; i + r <= n; ++i) {
    double level = INFINITY;
    for (std::size_t k = i; k < i + r; ++k) {
      const double v = x[k * stride + offset];
      if (std::isnan(v)) return {NAN, static_cast<int>(k)};
      level = std::min(level, v);
    }
    if (level > best) {
      best = level;
      at = static_cast<int>(i);
    }
  }
  return {n == 0 ? 0.0 : best, at};
}

}  // namespace han::validator::stage1
