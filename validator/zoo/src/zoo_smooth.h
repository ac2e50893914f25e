// Smooth scalar profiles for the zoo's planners. Each is C2 where it meets a constant (zero first and
// second derivatives at its ends), so trajectories stitched from them have continuous accelerations.
#pragma once

#include <algorithm>
#include <cmath>

namespace han::validator::zoo {

inline constexpr double kPi = 3.14159265358979323846;

/// Minimum-jerk (quintic) step 0→1 over s ∈ [0, 1], clamped outside.
inline double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

/// min_jerk over [t0, t1] in time.
inline double ramp(double t, double t0, double t1) { return min_jerk((t - t0) / (t1 - t0)); }

/// Bump 0→1→0 over s ∈ [0, 1]: 64 s³(1−s)³, peak 1 at s = ½, zero outside.
inline double bump(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double u = s * (1.0 - s);
  return 64.0 * u * u * u;
}

/// A window that rises over [t0, t0+r], holds 1, and falls over [t1−r, t1]; zero outside.
inline double window(double t, double t0, double t1, double r) {
  return ramp(t, t0, t0 + r) * (1.0 - ramp(t, t1 - r, t1));
}

/// sin(2π f (t − t0)) faded in and out by `window` over [t0, t1] with ramps of `r` seconds.
inline double faded_sine(double t, double f, double t0, double t1, double r) {
  return std::sin(2.0 * kPi * f * (t - t0)) * window(t, t0, t1, r);
}

}  // namespace han::validator::zoo
