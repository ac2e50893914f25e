// `hanctl eval`: the cases on a pool of threads. Gate::run is thread-safe (each run makes its own mjData
// from the gate's shared, read-only model); rows are written by case index, so the output does not
// depend on the number of jobs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "han/validator/eval.h"

namespace han::validator {
namespace {

EvalRow row_of(const EvalCase& c) {
  EvalRow r;
  r.name = c.name;
  r.clip = c.clip;
  r.kind = c.kind;
  r.feasible = c.feasible;
  r.start_s = c.start_s;
  return r;
}

EvalRow evaluate(const Gate& gate, const EvalCase& c, const GateOptions& go) {
  EvalRow r = row_of(c);
  if (c.input_error) {
    r.error_code = c.input_error->code;
    r.reasons.push_back({"input_refused", 0, 0, c.input_error->code + ": " + c.input_error->detail});
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto g = gate.run(c.motion, go);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!g) {
    r.error_code = g.error().code;
    r.reasons.push_back({"gate_error", 0, 0, g.error().code + ": " + g.error().detail});
    return r;
  }
  r.ran = true;
  r.survived = g->survived;
  r.band = g->band;
  r.band_name = g->band_name;
  r.tracked_s = g->tracked_s;
  r.duration_s = g->duration_s;
  r.mpjpe_mm = g->mpjpe_mm;
  r.foot_skate_cm_s = g->foot_skate_cm_s;
  r.residual_g_mean = g->residual_g_mean;
  r.residual_g_peak = g->residual_g_peak;
  r.residual_g_window_peak = g->residual_g_window_peak;
  r.checks = g->stage1.checks;
  r.assist_g_mean = g->assist_g_mean;
  r.assist_g_peak = g->assist_g_peak;
  r.reasons = g->reasons;
  return r;
}

// The cases longest first (by frames; ties in case order), so that the pool does not end on one long case
// while the other workers idle. Rows still go to each case's own index.
std::vector<std::size_t> longest_first(const std::vector<EvalCase>& cases) {
  std::vector<std::size_t> order(cases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cases[a].motion.frames.size() > cases[b].motion.frames.size();
  });
  return order;
}

}  // namespace

std::vector<EvalRow> run_eval(const Gate& gate, const std::vector<EvalCase>& cases, const EvalRunOptions& options) {
  std::vector<EvalRow> rows(cases.size());
  GateOptions go;
  go.assist_budget = options.assist_budget;
  go.keep_series = false;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = std::min<std::size_t>(options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : hw,
                                                 std::max<std::size_t>(cases.size(), 1));
  const std::vector<std::size_t> order = longest_first(cases);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (std::size_t n = next++; n < cases.size(); n = next++) {
      const std::size_t i = order[n];
      rows[i] = evaluate(gate, cases[i], go);
      if (!options.progress) continue;
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(++done, cases.size());
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return rows;
}

}  // namespace han::validator
