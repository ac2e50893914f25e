#include "quality.h"

#include <algorithm>

namespace han::gateway {

double base_quality(const std::map<std::string, double>& scores, const QualityConfig& q) {
  double q0 = 0;
  for (const auto& [name, w] : q.score_weights) {
    auto it = scores.find(name);
    if (it != scores.end()) q0 += w * it->second;
  }
  return q0;
}

double quality(double q0, std::optional<double> novelty, double diversity, const QualityConfig& q) {
  const double value = q.lambda0 * q0 + q.lambda1 * novelty.value_or(0.0) + q.lambda2 * diversity;
  return std::clamp(value, 0.0, 1.0);
}

registry::WeightFactors weight_factors(const std::string& task, double diversity, int band, const QualityConfig& q,
                                       const validator::BandConfig& bands) {
  registry::WeightFactors f;
  auto it = q.task_weights.find(task);
  f.task_weight = it == q.task_weights.end() ? q.default_task_weight : it->second;
  f.diversity_multiplier = 1.0 + q.diversity_gain * diversity;
  const auto index = static_cast<std::size_t>(std::clamp(band, 0, static_cast<int>(bands.multipliers.size()) - 1));
  f.band_multiplier = bands.multipliers[index];
  return f;
}

}  // namespace han::gateway
