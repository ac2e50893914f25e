// The gate's speed. 1. On the zoo's walking motion: real-time factor (simulated s per wall s) of a full gate
// run, and its ratio to a bare mj_step loop of the gate's model and timestep (same number of steps, from
// the same first state, zero torques) measured in the same run. 2. `hanctl eval`'s runner on real motion
// (the first N 10-s windows of a folder, 60 fps CSV): cases per second with 1 and with 2 worker threads,
// and their ratio. The load average is printed beside both (the numbers mean little on a busy machine).
// Usage: bench_validator [motion] [seconds] [eval_dir] [eval_cases]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <stdlib.h>  // getloadavg

#include "han/validator/eval.h"
#include "han/validator/gate.h"
#include "han/validator/gate_setup.h"
#include "han/validator/zoo.h"

namespace hv = han::validator;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Wall seconds for `steps` plain mj_step calls from the motion's first frame.
double bare_loop(const mjModel* m, const hv::Motion& motion, const hv::Robot& robot, long steps) {
  const std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  const auto& f = motion.frames.front();
  for (int k = 0; k < 3; ++k) d->qpos[k] = f.root_pos[static_cast<std::size_t>(k)];
  for (int k = 0; k < 4; ++k) d->qpos[3 + k] = f.root_quat_wxyz[static_cast<std::size_t>(k)];
  for (std::size_t j = 0; j < f.joints.size(); ++j) d->qpos[robot.joint_qpos_adr[j]] = f.joints[j];
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) mj_step(m, d.get());
  return seconds_since(t0);
}

void print_load() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("load average %.2f %.2f %.2f\n", load[0], load[1], load[2]);
}

// Wall seconds of run_eval over `cases` with `jobs` threads.
double eval_wall(const hv::Gate& gate, const std::vector<hv::EvalCase>& cases, int jobs) {
  hv::EvalRunOptions o;
  o.jobs = jobs;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = hv::run_eval(gate, cases, o);
  return seconds_since(t0);
}

void bench_eval_scaling(const hv::Gate& gate, const std::string& dir, std::size_t count) {
  hv::EvalLoadOptions lo;
  lo.csv_fps = 60;
  lo.window_s = 10;
  lo.max_windows = 1;
  auto cases = hv::load_eval_cases(dir, gate.robot(), lo);
  if (!cases) {
    std::printf("eval scaling skipped: %s\n", cases.error().detail.c_str());
    return;
  }
  if (cases->size() > count) cases->resize(count);
  print_load();
  const double one = eval_wall(gate, *cases, 1);
  const double two = eval_wall(gate, *cases, 2);
  std::printf("eval, %zu windows of %s: --jobs 1 %.2f s (%.2f cases/s), --jobs 2 %.2f s (%.2f cases/s)\n",
              cases->size(), dir.c_str(), one, static_cast<double>(cases->size()) / one, two,
              static_cast<double>(cases->size()) / two);
  std::printf("eval throughput, 2 jobs / 1 job: %.2f×\n", one / two);
  print_load();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "walk_0.5";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  const std::string eval_dir = argc > 3 ? argv[3] : HAN_SOURCE_DIR "/../shared/reference/motions/g1_moves";
  const auto eval_cases = static_cast<std::size_t>(argc > 4 ? std::atoi(argv[4]) : 10);
  auto loaded = hv::load_gate(HAN_SOURCE_DIR "/robots", "unitree_g1", HAN_SOURCE_DIR "/config/gate.json");
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().detail.c_str());
    return 1;
  }
  const hv::Gate& gate = *loaded;
  const hv::Robot* robot = &gate.robot();
  auto motion = hv::make_feasible(*robot, name, seconds);
  if (!motion) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), motion.error().detail.c_str());
    return 1;
  }
  print_load();
  double best_gate = 1e300, sim_s = 0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = gate.run(*motion, hv::GateOptions{.assist_budget = std::nullopt, .keep_series = false});
    best_gate = std::min(best_gate, seconds_since(t0));
    sim_s = r->sim_seconds;
  }
  const mjModel* m = gate.robot().model.get();
  const long steps = std::lround(sim_s / m->opt.timestep);
  double best_bare = 1e300;
  for (int rep = 0; rep < 3; ++rep) best_bare = std::min(best_bare, bare_loop(m, *motion, gate.robot(), steps));
  std::printf("motion %s: %.2f s simulated (%ld steps of %.4f s)\n", name.c_str(), sim_s, steps, m->opt.timestep);
  std::printf("gate run (stage 1 + reference + stage 2 + bands): %.3f s wall, real-time factor %.1f\n", best_gate,
              sim_s / best_gate);
  std::printf("bare mj_step loop, same model and steps:          %.3f s wall, real-time factor %.1f\n", best_bare,
              sim_s / best_bare);
  std::printf("gate / bare mj_step: %.2f×\n", best_gate / best_bare);
  if (eval_cases > 0) bench_eval_scaling(gate, eval_dir, eval_cases);
  return 0;
}
