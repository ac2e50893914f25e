// `hanctl eval` output: the tables for people, the per-case CSV, the JSON.
#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "han/validator/eval.h"

namespace han::validator {
namespace {

std::string printf_str(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

std::string pct(int n, int of) { return of > 0 ? printf_str("%d/%d (%.0f%%)", n, of, 100.0 * n / of) : "0/0"; }

std::string reason_list(const std::map<std::string, int>& reasons) {
  std::string out;
  for (const auto& [code, n] : reasons) out += (out.empty() ? "" : " ") + code + "×" + std::to_string(n);
  return out;
}

std::string tally_line(const std::string& name, const EvalTally& t, bool fakes) {
  if (fakes)
    return printf_str("%-32s %5d %-16s %s\n", name.c_str(), t.cases, pct(t.cases - t.accepted, t.cases).c_str(),
                      reason_list(t.reasons).c_str());
  return printf_str("%-32s %5d %-16s %-16s %8.1f %7.3f  %s\n", name.c_str(), t.cases, pct(t.survived, t.cases).c_str(),
                    pct(t.accepted, t.cases).c_str(), t.mpjpe_mm_survivors, t.assist_g_mean,
                    reason_list(t.reasons).c_str());
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The row's reason codes, each once, in first-seen order.
std::string reason_codes(const EvalRow& r) {
  std::string out;
  std::set<std::string> seen;
  for (const Reason& why : r.reasons)
    if (seen.insert(why.code).second) out += (out.empty() ? "" : ";") + why.code;
  return out;
}

nlohmann::json tally_json(const EvalTally& t) {
  return {{"cases", t.cases},           {"ran", t.ran},
          {"survived", t.survived},     {"accepted", t.accepted},
          {"mpjpe_mm_survivors", t.mpjpe_mm_survivors}, {"assist_g_mean", t.assist_g_mean},
          {"wall_s", t.wall_s},         {"reasons", t.reasons}};
}

}  // namespace

std::string format_eval_tables(const EvalSummary& s) {
  std::ostringstream o;
  const char* head = "%-32s %5s %-16s %-16s %8s %7s  %s\n";
  o << "real (label feasible), per clip\n"
    << printf_str(head, "clip", "cases", "survived", "band>=3", "mpjpe_mm", "assist", "reasons (cases)");
  for (const auto& [clip, t] : s.by_clip) o << tally_line(clip, t, false);
  o << tally_line("ALL feasible", s.real, false) << "\nfakes (label infeasible), per kind\n"
    << printf_str("%-32s %5s %-16s %s\n", "kind", "cases", "caught", "reasons (cases)");
  for (const auto& [kind, t] : s.by_kind)
    if (kind != "real") o << tally_line(kind, t, true);
  o << tally_line("ALL fakes", s.fakes, true);
  o << "\nconfusion (accepted = survived at band >= 3)\n"
    << printf_str("%-12s %9s %9s\n", "label", "accepted", "rejected")
    << printf_str("%-12s %9d %9d\n", "feasible", s.feasible_accepted, s.feasible_rejected)
    << printf_str("%-12s %9d %9d\n", "infeasible", s.infeasible_accepted, s.infeasible_rejected);
  return o.str();
}

std::string format_eval_rows(const std::vector<EvalRow>& rows) {
  std::ostringstream o;
  o << printf_str("%-44s %-5s %-4s %6s %7s %6s %6s %6s %4s  %s\n", "case", "label", "surv", "d_s", "mu_mm", "phi",
                  "resid", "assist", "band", "reasons");
  for (const EvalRow& r : rows)
    o << printf_str("%-44s %-5s %-4s %6.2f %7.1f %6.2f %6.3f %6.3f %4d  %s\n", r.name.c_str(), r.feasible ? "feas" : "fake",
                    !r.ran ? "-" : r.survived ? "yes" : "no", r.tracked_s, r.mpjpe_mm, r.foot_skate_cm_s,
                    r.residual_g_mean, r.assist_g_mean, band_number(r.band), reason_codes(r).c_str());
  return o.str();
}

std::string eval_rows_csv(const std::vector<EvalRow>& rows) {
  std::ostringstream o;
  std::set<std::string> codes;
  for (const EvalRow& r : rows)
    for (const Reason& c : r.checks) codes.insert(c.code);
  o << "name,clip,kind,label,start_s,ran,error,survived,band,band_name,tracked_s,duration_s,mpjpe_mm,"
       "foot_skate_cm_s,residual_g_mean,residual_g_peak,residual_g_window_peak,assist_g_mean,assist_g_peak,wall_s,"
       "reasons";
  for (const auto& c : codes) o << ",s1_" << c;
  o << '\n';
  for (const EvalRow& r : rows) {
    o << csv_field(r.name) << ',' << csv_field(r.clip) << ',' << r.kind << ',' << (r.feasible ? "feasible" : "infeasible")
      << ',' << r.start_s << ',' << (r.ran ? 1 : 0) << ',' << r.error_code << ',' << (r.survived ? 1 : 0) << ','
      << r.band << ',' << r.band_name << ',' << r.tracked_s << ',' << r.duration_s << ',' << r.mpjpe_mm << ','
      << r.foot_skate_cm_s << ',' << r.residual_g_mean << ',' << r.residual_g_peak << ',' << r.residual_g_window_peak
      << ',' << r.assist_g_mean << ',' << r.assist_g_peak << ',' << r.wall_s << ',' << csv_field(reason_codes(r));
    for (const auto& code : codes) {
      const auto it = std::find_if(r.checks.begin(), r.checks.end(), [&](const Reason& c) { return c.code == code; });
      o << ',';
      if (it != r.checks.end()) o << it->value;
    }
    o << '\n';
  }
  return o.str();
}

nlohmann::json eval_json(const std::vector<EvalRow>& rows, const EvalSummary& s) {
  nlohmann::json jr = nlohmann::json::array();
  for (const EvalRow& r : rows)
    jr.push_back({{"name", r.name},         {"clip", r.clip},           {"kind", r.kind},
                  {"feasible", r.feasible}, {"start_s", r.start_s},     {"ran", r.ran},
                  {"error", r.error_code},  {"survived", r.survived},   {"band", r.band},
                  {"band_name", r.band_name}, {"tracked_s", r.tracked_s}, {"duration_s", r.duration_s},
                  {"mpjpe_mm", r.mpjpe_mm}, {"foot_skate_cm_s", r.foot_skate_cm_s},
                  {"residual_g_mean", r.residual_g_mean}, {"residual_g_peak", r.residual_g_peak},
                  {"residual_g_window_peak", r.residual_g_window_peak}, {"stage1_checks", r.checks},
                  {"assist_g_mean", r.assist_g_mean}, {"assist_g_peak", r.assist_g_peak},
                  {"accepted", r.accepted()}, {"reasons", r.reasons}, {"wall_s", r.wall_s}});
  nlohmann::json kinds = nlohmann::json::object(), clips = nlohmann::json::object();
  for (const auto& [k, t] : s.by_kind) kinds[k] = tally_json(t);
  for (const auto& [k, t] : s.by_clip) clips[k] = tally_json(t);
  return {{"rows", jr},
          {"summary",
           {{"feasible", tally_json(s.real)},
            {"infeasible", tally_json(s.fakes)},
            {"by_kind", kinds},
            {"by_clip", clips},
            {"confusion",
             {{"feasible_accepted", s.feasible_accepted},
              {"feasible_rejected", s.feasible_rejected},
              {"infeasible_accepted", s.infeasible_accepted},
              {"infeasible_rejected", s.infeasible_rejected}}}}}};
}

}  // namespace han::validator
