// Derivatives of sampled capture data from a smoothing fit (Savitzky–Golay: a least-squares quadratic
// over a sliding window of samples), not from raw finite differences: a one-frame jitter of a few mm is
// an acceleration of tens of g when differenced twice, and physics should not read it as a force.
//
// The window is set by a stated cutoff frequency: the narrowest window whose smoothing response at the
// cutoff is at most 1/√2 (−3 dB), so the same cutoff gives the same physics at 30, 60 or 120 fps.
#pragma once

#include <vector>

namespace han::validator {

class SmoothingFit {
 public:
  /// Half-width from the cutoff at `rate_hz` (cutoff ≤ 0 or ≥ the Nyquist rate: half-width 1, the
  /// central differences' three samples).
  SmoothingFit(double rate_hz, double cutoff_hz);

  int half_width() const { return half_; }
  double rate_hz() const { return rate_; }
  /// The −3 dB frequency of the chosen window (≤ the cutoff asked for, or the Nyquist rate).
  double cutoff_hz() const { return cutoff_; }

  /// Fits `y` (n samples): the smoothed value and its first and second time derivatives per sample.
  /// Windows are shifted inward at the ends; fewer than 3 samples give a straight line.
  void fit(const std::vector<double>& y, std::vector<double>& value, std::vector<double>& d1,
           std::vector<double>& d2) const;

 private:
  double rate_ = 30, cutoff_ = 0;
  int half_ = 1;
};

}  // namespace han::validator
