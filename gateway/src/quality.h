// Internal: SPEC §2 step 6 (Eq. 3 and 6) and the Eq. 1 factors of the eligibility weight.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "han/gateway/config.h"
#include "han/registry/records.h"
#include "han/validator/bands.h"

namespace han::gateway {

/// Q0 = Σ w_k V_k over the configured score weights (Eq. 3).
double base_quality(const std::map<std::string, double>& scores, const QualityConfig& q);
/// Q = clip(λ0 Q0 + λ1 N + λ2 Δ, 0, 1) (Eq. 6); N = 0 when no embedding was given (novelty not shown is
/// not credited).
double quality(double q0, std::optional<double> novelty, double diversity, const QualityConfig& q);
/// w(task), α(Δ) = 1 + gain·Δ and m(band) from the band schedule (never from the request).
registry::WeightFactors weight_factors(const std::string& task, double diversity, int band,
                                       const QualityConfig& q, const validator::BandConfig& bands);

}  // namespace han::gateway
