// `hanctl eval --stage1-only`: stage 1 of every case, without the simulation.
#include "eval_row.h"
#include "han/validator/eval.h"
#include "stage1_result.h"

namespace han::validator {
namespace {

// What stage 1 alone rejects: the bands' reject rules with stage 2 taken as perfect (survived, tracked
// to the end), so that only stage-1 reasons remain.
std::vector<Reason> stage1_reject_reasons(const Stage1Result& s1, double duration_s, const BandConfig& bands) {
  BandInput in;
  in.survived = true;
  in.tracked_s = duration_s;
  in.foot_skate_cm_s = s1.foot_skate_cm_s;
  for (const auto& v : s1.violations) in.kinematic_violations.push_back(v.as_reason());
  in.residual_g_mean = s1.residual_g_mean;
  in.residual_g_window_peak = s1.residual_g_window_peak;
  const BandVerdict v = assign_band(in, bands);
  return v.band == Band::reject ? v.reasons : std::vector<Reason>{};
}

}  // namespace

std::vector<EvalRow> run_eval_stage1(const Gate& gate, const std::vector<EvalCase>& cases,
                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<EvalRow> rows;
  rows.reserve(cases.size());
  for (const EvalCase& c : cases) {
    EvalRow r = row_of(c);
    auto s1 = c.input_error ? Result<Stage1Result>(*c.input_error)
                            : run_stage1(gate.robot(), c.motion, gate.config().stage1);
    if (s1) {
      r.ran = true;
      r.checks = s1->checks;
      r.residual_g_mean = s1->residual_g_mean;
      r.residual_g_window_peak = s1->residual_g_window_peak;
      r.foot_skate_cm_s = s1->foot_skate_cm_s;
      r.duration_s = c.motion.duration_s();
      r.reasons = stage1_reject_reasons(*s1, r.duration_s, gate.config().bands);
    } else {
      r.error_code = s1.error().code;
    }
    rows.push_back(std::move(r));
    if (progress) progress(rows.size(), cases.size());
  }
  return rows;
}

}  // namespace han::validator
