// `hanctl eval`: the distributions of stage 1's check values over feasible cases and over each fake
// kind — the numbers its thresholds are set from (docs/validator.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "han/validator/eval.h"

namespace han::validator {
namespace {

// Nearest-rank percentile of sorted values; NaN sorts last and is reported as such.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const auto k = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, k == 0 ? 0 : k - 1)];
}

void sort_values(std::vector<double>& v) {
  std::sort(v.begin(), v.end(), [](double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; });
}

// Every row's values by code: the stage-1 checks plus the stage-1 statistics the bands read, with the
// bands' limits.
std::vector<Reason> values_of(const EvalRow& r, const BandConfig& bands) {
  std::vector<Reason> v = r.checks;
  v.push_back({"residual_g_mean", r.residual_g_mean, bands.reject_max_residual_mean_g, ""});
  v.push_back({"residual_g_window_peak", r.residual_g_window_peak, bands.reject_max_residual_window_g, ""});
  v.push_back({"foot_skate_cm_s", r.foot_skate_cm_s, bands.reject_max_skate_cm_s, ""});
  return v;
}

}  // namespace

std::string format_check_distributions(const std::vector<EvalRow>& rows, const BandConfig& bands) {
  std::map<std::string, double> limits;
  std::map<std::string, std::vector<double>> real;
  std::map<std::string, std::map<std::string, std::vector<double>>> fake;  // code → kind → values
  for (const EvalRow& r : rows) {
    if (!r.ran) continue;
    for (const Reason& c : values_of(r, bands)) {
      if (!std::isnan(c.limit)) limits[c.code] = c.limit;
      (r.feasible ? real[c.code] : fake[c.code][r.kind]).push_back(c.value);
    }
  }
  std::set<std::string> kinds;
  for (auto& [code, by_kind] : fake)
    for (auto& [kind, v] : by_kind) kinds.insert(kind);
  std::ostringstream o;
  char buf[64];
  o << "stage-1 values: feasible percentiles, then the median of each fake kind\n" << "code limit p50 p95 p99 max";
  for (const auto& k : kinds) o << ' ' << k;
  o << '\n';
  for (auto& [code, v] : real) {
    sort_values(v);
    std::snprintf(buf, sizeof buf, "%s %.4g", code.c_str(), limits.count(code) ? limits[code] : NAN);
    o << buf;
    for (double p : {50.0, 95.0, 99.0, 100.0}) {
      std::snprintf(buf, sizeof buf, " %.4g", percentile(v, p));
      o << buf;
    }
    for (const auto& k : kinds) {
      auto f = fake[code][k];
      sort_values(f);
      std::snprintf(buf, sizeof buf, " %.4g", percentile(f, 50));
      o << buf;
    }
    o << '\n';
  }
  return o.str();
}

}  // namespace han::validator
