// `hanctl eval --stage1-only`: stage 1 of every case, without the simulation.
#include "han/validator/eval.h"
#include "stage1_result.h"

namespace han::validator {

std::vector<EvalRow> run_eval_stage1(const Gate& gate, const std::vector<EvalCase>& cases,
                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<EvalRow> rows;
  rows.reserve(cases.size());
  for (const EvalCase& c : cases) {
    EvalRow r;
    r.name = c.name;
    r.clip = c.clip;
    r.kind = c.kind;
    r.feasible = c.feasible;
    r.start_s = c.start_s;
    auto s1 = c.input_error ? Result<Stage1Result>(*c.input_error)
                            : run_stage1(gate.robot(), c.motion, gate.config().stage1);
    if (s1) {
      r.ran = true;
      r.checks = s1->checks;
      r.residual_g_mean = s1->residual_g_mean;
      r.residual_g_window_peak = s1->residual_g_window_peak;
    } else {
      r.error_code = s1.error().code;
    }
    rows.push_back(std::move(r));
    if (progress) progress(rows.size(), cases.size());
  }
  return rows;
}

}  // namespace han::validator
