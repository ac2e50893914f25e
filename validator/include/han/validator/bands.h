// SPEC §5.4 bands: the gate's verdict from the two stages' numbers, with the reasons behind it.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"
#include "han/validator/reason.h"

namespace han::validator {

/// SPEC §5.4's bands, worst to best. The number is what the attestation's `uint8 band` and the JSON
/// `band` carry; names and multipliers come from BandConfig (indexed by the number).
enum class Band : std::uint8_t { reject = 0, reduced = 1, low = 2, C = 3, B = 4, A = 5 };

/// The band's number, 0 (reject) … 5 (A).
constexpr int band_number(Band b) { return static_cast<int>(b); }
/// Accepted by the gate (SPEC §5.4: C or better earns rewards; below C the episode is stored, not paid).
constexpr bool is_accepted(Band b) { return b >= Band::C; }
/// Writes the band's number (so reports, tests and logs show what the attestation carries).
inline std::ostream& operator<<(std::ostream& o, Band b) { return o << band_number(b); }
/// JSON: the band's number.
inline void to_json(nlohmann::json& j, Band b) { j = band_number(b); }

struct BandConfig {
  double reject_min_tracked_s = 1.0;     ///< d below this: reject (spam)
  double reject_max_skate_cm_s = 30.0;   ///< φ above this: reject (skate spam; SPEC §5.4 says 20, measured: docs)
  double reject_max_residual_mean_g = 0.25;  ///< stage-1 residual mean above this: reject
  /// Stage-1 residual windowed peak (max over windows of stage1.residual_window_s of the mean) above
  /// this: reject. Windowed, so that a frame where a hovering real foot loses its contact does not count.
  double reject_max_residual_window_g = 0.8;
  double reduced_max_tracked_s = 2.0;    ///< failed with d below this: reduced, otherwise low
  double b_max_mpjpe_mm = 80, b_max_skate_cm_s = 8;
  double a_max_mpjpe_mm = 50, a_max_skate_cm_s = 5;
  double ab_max_assist_g = -1;           ///< A and B also need assist mean ≤ this (negative: not required)
  std::array<std::string, 6> names{"reject", "reduced", "low", "C", "B", "A"};
  std::array<double, 6> multipliers{0.0, 0.1, 0.3, 0.5, 0.8, 1.0};
};

Result<BandConfig> band_config_from_json(const nlohmann::json& j, const std::string& field = "bands");
nlohmann::json to_json(const BandConfig& c);

struct BandInput {
  bool survived = false;
  double tracked_s = 0;
  double mpjpe_mm = 0;
  double foot_skate_cm_s = 0;   ///< φ on the reference (stage 1)
  std::vector<Reason> kinematic_violations;  ///< stage-1 hard violations
  double residual_g_mean = 0, residual_g_window_peak = 0;
  double assist_g_mean = 0;
};

struct BandVerdict {
  Band band = Band::reject;
  std::string name;
  double multiplier = 0;
  std::vector<Reason> reasons;  ///< why not a higher band
};

BandVerdict assign_band(const BandInput& in, const BandConfig& c);

}  // namespace han::validator
