// Resampling a motion spline to a control rate, with finite-difference qvel and qacc (see resample.h).
#include <algorithm>
#include <cmath>

#include "resample.h"

namespace han::validator {

Result<StateTrajectory> resample(const MotionSpline& spline, const mjModel* m, double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0)
    return make_error("resample_bad_rate", "the sampling rate must be positive", "rate_hz");
  const QposLayout& l = spline.layout();
  StateTrajectory s;
  s.rate_hz = rate_hz;
  s.nq = l.nq;
  s.nv = l.nv;
  s.count = static_cast<int>(std::floor(spline.duration_s() * rate_hz + 1e-9)) + 1;
  const auto count = static_cast<std::size_t>(s.count);
  s.qpos.resize(count * l.nq);
  s.qvel.assign(count * l.nv, 0.0);
  s.qacc.assign(count * l.nv, 0.0);
  for (int k = 0; k < s.count; ++k) spline.eval_qpos(k / rate_hz, s.qpos.data() + static_cast<std::size_t>(k) * l.nq);
  if (s.count < 2) return s;
  const double h = 1.0 / rate_hz;
  // fwd[k] = (q_{k+1} ⊖ q_k) / h, k = 0 … count−2.
  std::vector<double> fwd((count - 1) * l.nv);
  for (int k = 0; k + 1 < s.count; ++k)
    mj_differentiatePos(m, fwd.data() + static_cast<std::size_t>(k) * l.nv, h,
                        s.qpos_at(k), s.qpos_at(k + 1));
  for (int k = 0; k < s.count; ++k) {
    const int lo = k == 0 ? 0 : k - 1;
    const int hi = k == s.count - 1 ? s.count - 2 : k;
    const double* vlo = fwd.data() + static_cast<std::size_t>(lo) * l.nv;
    const double* vhi = fwd.data() + static_cast<std::size_t>(hi) * l.nv;
    double* v = s.qvel.data() + static_cast<std::size_t>(k) * l.nv;
    for (int i = 0; i < l.nv; ++i) v[i] = lo == hi ? vlo[i] : 0.5 * (vlo[i] + vhi[i]);
  }
  for (int k = 0; k < s.count; ++k) {
    const int c = std::clamp(k, 1, s.count - 2);  // ends copy their neighbour
    if (s.count < 3) break;
    const double* vlo = fwd.data() + static_cast<std::size_t>(c - 1) * l.nv;
    const double* vhi = fwd.data() + static_cast<std::size_t>(c) * l.nv;
    double* a = s.qacc.data() + static_cast<std::size_t>(k) * l.nv;
    for (int i = 0; i < l.nv; ++i) a[i] = (vhi[i] - vlo[i]) / h;
  }
  return s;
}

Result<StateTrajectory> resample(const Motion& motion, const QposLayout& layout, const mjModel* m,
                                 double rate_hz) {
  return resample(MotionSpline(motion, layout), m, rate_hz);
}

}  // namespace han::validator
