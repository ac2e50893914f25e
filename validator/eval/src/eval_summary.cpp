// `hanctl eval`: counts over rows — per label, per fake kind, per clip — and the confusion matrix.
#include <set>

#include "han/validator/eval.h"

namespace han::validator {

void EvalTally::add(const EvalRow& r) {
  ++cases;
  wall_s += r.wall_s;
  std::set<std::string> codes;
  for (const Reason& why : r.reasons) codes.insert(why.code);
  for (const std::string& code : codes) ++reasons[code];
  if (!r.ran) return;
  ++ran;
  assist_g_mean += r.assist_g_mean;
  if (r.survived) {
    ++survived;
    mpjpe_mm_survivors += r.mpjpe_mm;
  }
  if (r.accepted()) ++accepted;
}

void EvalTally::finish() {
  if (survived > 0) mpjpe_mm_survivors /= survived;
  if (ran > 0) assist_g_mean /= ran;
}

EvalSummary summarize_eval(const std::vector<EvalRow>& rows) {
  EvalSummary s;
  for (const EvalRow& r : rows) {
    (r.feasible ? s.real : s.fakes).add(r);
    s.by_kind[r.kind].add(r);
    if (r.feasible) s.by_clip[r.clip].add(r);
    if (r.feasible) {
      ++(r.accepted() ? s.feasible_accepted : s.feasible_rejected);
    } else {
      ++(r.accepted() ? s.infeasible_accepted : s.infeasible_rejected);
    }
  }
  s.real.finish();
  s.fakes.finish();
  for (auto& [k, t] : s.by_kind) t.finish();
  for (auto& [k, t] : s.by_clip) t.finish();
  return s;
}

}  // namespace han::validator
