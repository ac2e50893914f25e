// SPEC §5.4: the band from the two stages' numbers. Reasons name every rule that held a motion back.
#include "han/validator/bands.h"

#include "gate_json.h"

namespace han::validator {
namespace {

std::vector<Reason> reject_reasons(const BandInput& in, const BandConfig& c) {
  std::vector<Reason> r = in.kinematic_violations;
  if (!(in.tracked_s >= c.reject_min_tracked_s)) r.push_back({"tracked_s", in.tracked_s, c.reject_min_tracked_s, "below"});
  if (exceeds(in.foot_skate_cm_s, c.reject_max_skate_cm_s))
    r.push_back({"foot_skate_cm_s", in.foot_skate_cm_s, c.reject_max_skate_cm_s, ""});
  if (exceeds(in.residual_g_mean, c.reject_max_residual_mean_g))
    r.push_back({"residual_g_mean", in.residual_g_mean, c.reject_max_residual_mean_g, ""});
  if (exceeds(in.residual_g_window_peak, c.reject_max_residual_window_g))
    r.push_back({"residual_g_window_peak", in.residual_g_window_peak, c.reject_max_residual_window_g, ""});
  return r;
}

// What keeps a surviving motion out of band `level` (4 = B, 5 = A).
std::vector<Reason> quality_gaps(const BandInput& in, const BandConfig& c, int level) {
  const double mu = level == 5 ? c.a_max_mpjpe_mm : c.b_max_mpjpe_mm;
  const double phi = level == 5 ? c.a_max_skate_cm_s : c.b_max_skate_cm_s;
  const std::string tag = level == 5 ? "a_" : "b_";
  std::vector<Reason> r;
  if (exceeds(in.mpjpe_mm, mu)) r.push_back({tag + "mpjpe_mm", in.mpjpe_mm, mu, ""});
  if (exceeds(in.foot_skate_cm_s, phi)) r.push_back({tag + "foot_skate_cm_s", in.foot_skate_cm_s, phi, ""});
  if (c.ab_max_assist_g >= 0 && exceeds(in.assist_g_mean, c.ab_max_assist_g))
    r.push_back({tag + "assist_g_mean", in.assist_g_mean, c.ab_max_assist_g, ""});
  return r;
}

}  // namespace

BandVerdict assign_band(const BandInput& in, const BandConfig& c) {
  BandVerdict v;
  v.reasons = reject_reasons(in, c);
  if (!v.reasons.empty()) {
    v.band = Band::reject;
  } else if (!in.survived) {
    v.band = in.tracked_s < c.reduced_max_tracked_s ? Band::reduced : Band::low;
    v.reasons.push_back({"not_survived", in.tracked_s, c.reduced_max_tracked_s,
                         in.tracked_s < c.reduced_max_tracked_s ? "tracked less than the limit" : "tracked at least the limit"});
  } else if (auto gap_b = quality_gaps(in, c, 4); !gap_b.empty()) {
    v.band = Band::C;
    v.reasons = gap_b;
  } else if (auto gap_a = quality_gaps(in, c, 5); !gap_a.empty()) {
    v.band = Band::B;
    v.reasons = gap_a;
  } else {
    v.band = Band::A;
  }
  const auto index = static_cast<std::size_t>(band_number(v.band));
  v.name = c.names[index];
  v.multiplier = c.multipliers[index];
  return v;
}

Result<BandConfig> band_config_from_json(const nlohmann::json& j, const std::string& field) {
  BandConfig c;
  JsonFields f(j, field);
  f.number("reject_min_tracked_s", c.reject_min_tracked_s, 0, 1e4);
  f.number("reject_max_skate_cm_s", c.reject_max_skate_cm_s, 0, 1e4);
  f.number("reject_max_residual_mean_g", c.reject_max_residual_mean_g, 0, 100);
  f.number("reject_max_residual_window_g", c.reject_max_residual_window_g, 0, 100);
  f.number("reduced_max_tracked_s", c.reduced_max_tracked_s, 0, 1e4);
  f.number("b_max_mpjpe_mm", c.b_max_mpjpe_mm, 0, 1e5);
  f.number("b_max_skate_cm_s", c.b_max_skate_cm_s, 0, 1e4);
  f.number("a_max_mpjpe_mm", c.a_max_mpjpe_mm, 0, 1e5);
  f.number("a_max_skate_cm_s", c.a_max_skate_cm_s, 0, 1e4);
  f.number("ab_max_assist_g", c.ab_max_assist_g, -1, 100);
  f.skip("names");
  f.skip("multipliers");
  if (auto e = f.finish()) return *e;
  if (j.contains("names")) {
    const auto& n = j.at("names");
    if (!n.is_array() || n.size() != 6) return make_error("config_invalid", "needs 6 names", field + ".names");
    for (std::size_t i = 0; i < 6; ++i) {
      if (!n[i].is_string()) return make_error("config_invalid", "names are strings", field + ".names");
      c.names[i] = n[i].get<std::string>();
    }
  }
  if (j.contains("multipliers")) {
    const auto& n = j.at("multipliers");
    if (!n.is_array() || n.size() != 6) return make_error("config_invalid", "needs 6 numbers", field + ".multipliers");
    for (std::size_t i = 0; i < 6; ++i) {
      if (!n[i].is_number()) return make_error("config_invalid", "multipliers are numbers", field + ".multipliers");
      c.multipliers[i] = n[i].get<double>();
    }
  }
  return c;
}

nlohmann::json to_json(const BandConfig& c) {
  return {{"reject_min_tracked_s", c.reject_min_tracked_s},
          {"reject_max_skate_cm_s", c.reject_max_skate_cm_s},
          {"reject_max_residual_mean_g", c.reject_max_residual_mean_g},
          {"reject_max_residual_window_g", c.reject_max_residual_window_g},
          {"reduced_max_tracked_s", c.reduced_max_tracked_s},
          {"b_max_mpjpe_mm", c.b_max_mpjpe_mm},
          {"b_max_skate_cm_s", c.b_max_skate_cm_s},
          {"a_max_mpjpe_mm", c.a_max_mpjpe_mm},
          {"a_max_skate_cm_s", c.a_max_skate_cm_s},
          {"ab_max_assist_g", c.ab_max_assist_g},
          {"names", c.names},
          {"multipliers", c.multipliers}};
}

}  // namespace han::validator
