// A centred moving average over the rows of a samples × cols array (the window shrinks at the ends).
// Internal: the tracker smooths the reference's CoM targets and residual wrench with it, and the
// tracking reference its grounding shift.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace han::validator {

inline void moving_average_rows(std::vector<double>& rows, int cols, int half) {
  if (half <= 0 || cols <= 0) return;
  const int n = static_cast<int>(rows.size()) / cols;
  std::vector<double> prefix(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(cols), 0.0);
  const auto at = [cols](int r, int c) { return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c); };
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < cols; ++c) prefix[at(r + 1, c)] = prefix[at(r, c)] + rows[at(r, c)];
  }
  for (int r = 0; r < n; ++r) {
    const int lo = std::max(0, r - half), hi = std::min(n - 1, r + half);
    for (int c = 0; c < cols; ++c) rows[at(r, c)] = (prefix[at(hi + 1, c)] - prefix[at(lo, c)]) / (hi - lo + 1);
  }
}

/// The mean of the first `count` rows (fewer when the array is shorter; empty when it has none).
inline std::vector<double> mean_of_first_rows(const std::vector<double>& rows, int cols, int count) {
  if (cols <= 0) return {};
  const int n = std::min(count, static_cast<int>(rows.size()) / cols);
  if (n <= 0) return {};
  std::vector<double> mean(static_cast<std::size_t>(cols), 0.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < cols; ++c) mean[static_cast<std::size_t>(c)] += rows[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)];
  for (double& v : mean) v /= n;
  return mean;
}

}  // namespace han::validator
