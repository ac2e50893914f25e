// Stage 1's smoothing fit (validator/src/smoothing_fit.h) and persistence rule (stage1_internal.h):
// exact on polynomials up to degree 2, a stated cutoff that means the same time window at any fps,
// capture jitter attenuated, human-speed motion kept; a peak must hold for `run` samples; NaN propagates.
#include <gtest/gtest.h>

#include <cmath>

#include "smoothing_fit.h"
#include "stage1_internal.h"

namespace han::validator {
namespace {

std::vector<double> sampled(int n, double rate, auto f) {
  std::vector<double> y;
  for (int i = 0; i < n; ++i) y.push_back(f(i / rate));
  return y;
}

TEST(SmoothingFit, ExactOnAQuadraticIncludingTheEnds) {
  const SmoothingFit fit(30, 8);
  std::vector<double> v, d1, d2;
  fit.fit(sampled(40, 30, [](double t) { return 1.0 + 2.0 * t - 3.0 * t * t; }), v, d1, d2);
  for (int i = 0; i < 40; ++i) {
    const double t = i / 30.0;
    EXPECT_NEAR(v[i], 1.0 + 2.0 * t - 3.0 * t * t, 1e-9) << i;
    EXPECT_NEAR(d1[i], 2.0 - 6.0 * t, 1e-7) << i;
    EXPECT_NEAR(d2[i], -6.0, 1e-5) << i;
  }
}

TEST(SmoothingFit, TheCutoffIsATimeWindowWhateverTheFrameRate) {
  const SmoothingFit a(30, 8), b(60, 8), c(120, 8);
  EXPECT_LE(a.cutoff_hz(), 8.0);
  EXPECT_GT(a.cutoff_hz(), 5.0);
  EXPECT_LE(b.cutoff_hz(), 8.0);
  EXPECT_GT(b.cutoff_hz(), 6.5);
  EXPECT_NEAR(a.half_width() / 30.0, c.half_width() / 120.0, 1.5 / 30.0);
  EXPECT_EQ(SmoothingFit(30, 0).half_width(), 1);   // off: central differences
  EXPECT_EQ(SmoothingFit(30, 20).half_width(), 1);  // above Nyquist: central differences
}

TEST(SmoothingFit, JitterIsAttenuatedHumanMotionIsKept) {
  const SmoothingFit fit(30, 8);
  std::vector<double> v, d1, d2;
  // ±6 mm alternating jitter: 21.6 m/s² (2.2 g) by second differences; the fit reads under a fifth of it.
  fit.fit(sampled(60, 30, [](double t) { return std::lround(t * 30) % 2 ? 0.006 : -0.006; }), v, d1, d2);
  for (int i = 5; i < 55; ++i) EXPECT_LT(std::abs(d2[i]), 0.2 * 4 * 0.006 * 900) << i;
  // A 1 Hz sway: its speed within 5 % (2 Hz would lose about 9 %: the fit is a low-pass, not a step).
  fit.fit(sampled(90, 30, [](double t) { return 0.1 * std::sin(2 * M_PI * t); }), v, d1, d2);
  for (int i = 10; i < 80; ++i) EXPECT_NEAR(d1[i], 0.1 * 2 * M_PI * std::cos(2 * M_PI * i / 30.0), 0.05 * 0.63) << i;
}

TEST(PersistentPeak, NeedsTheLevelHeldForTheRun) {
  const std::vector<double> x{0, 5, 0, 3, 3, 3, 0};
  EXPECT_EQ(stage1::persistent_peak(x, 1, 0, 1), (std::pair<double, int>{5.0, 1}));
  EXPECT_EQ(stage1::persistent_peak(x, 1, 0, 3), (std::pair<double, int>{3.0, 3}));
  EXPECT_EQ(stage1::persistent_peak(x, 1, 0, 4).first, 0.0);
  // Strided: the second column of a 2-column table.
  const std::vector<double> t{9, 1, 9, 2, 9, 2};
  EXPECT_EQ(stage1::persistent_peak(t, 2, 1, 2).first, 2.0);
  const std::vector<double> nan{0, 1, NAN, 1};
  EXPECT_TRUE(std::isnan(stage1::persistent_peak(nan, 1, 0, 2).first));
}

}  // namespace
}  // namespace han::validator
