// The gate's speed. 1. On the zoo's walking motion: real-time factor (simulated s per wall s) of a full gate
// run, and its ratio to two bare mj_step loops of the gate's model and timestep measured in the same run:
// the fair one replays the gate's own inputs (ctrl, dof_damping, the assist's xfrc_applied, recorded by a
// gate run) on a fresh mjData, so it does the same physics (checked: it ends in the gate's final state);
// the old one runs the same number of steps from the same first state with zero torques (the robot
// collapses, so its contact work differs); in wall time and in the thread's CPU time (the one to read on a
// loaded machine), best of 5 alternated runs each. 2. `hanctl eval`'s runner on real motion
// (the first N 10-s windows of a folder, 60 fps CSV): cases per second with 1 and with 2 worker threads,
// three alternating runs, their ratios and the process CPU time of each. The load average is printed
// beside both (the wall numbers mean little on a busy machine).
// Usage: bench_validator [motion] [seconds] [eval_dir] [eval_cases] [gate_config] (--help says more)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <stdlib.h>  // getloadavg
#include <time.h>    // clock_gettime

#include <mujoco/mujoco.h>

#include "han/validator/eval.h"
#include "han/validator/gate.h"
#include "han/validator/gate_setup.h"
#include "han/validator/zoo.h"
#include "stage2_run.h"  // validator/src: Stage2Inputs, replay_stage2_inputs

namespace hv = han::validator;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of this process (CLOCK_PROCESS_CPUTIME_ID) or of the calling thread (CLOCK_THREAD_CPUTIME_ID):
// unlike wall time, not lengthened by other processes taking the core.
double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double wall = 0, cpu = 0;
};

// The best (least) wall and, separately, the least CPU time of several repetitions.
void keep_best(Timing& best, const Timing& t) {
  best.wall = std::min(best.wall, t.wall);
  best.cpu = std::min(best.cpu, t.cpu);
}

// Wall seconds for `steps` plain mj_step calls from the motion's first frame, zero inputs (the robot collapses).
double collapse_loop(const mjModel* m, const hv::Motion& motion, const hv::Robot& robot, long steps) {
  const std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  const auto& f = motion.frames.front();
  for (int k = 0; k < 3; ++k) d->qpos[k] = f.root_pos[static_cast<std::size_t>(k)];
  for (int k = 0; k < 4; ++k) d->qpos[3 + k] = f.root_quat_wxyz[static_cast<std::size_t>(k)];
  for (std::size_t j = 0; j < f.joints.size(); ++j) d->qpos[robot.joint_qpos_adr[j]] = f.joints[j];
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) mj_step(m, d.get());
  return seconds_since(t0);
}

using ModelCopy = std::unique_ptr<mjModel, void (*)(mjModel*)>;

// Wall and thread CPU seconds of mj_step replaying `in` on a fresh mjData and model copy; `same` says
// whether it ended in the recorded final state bit for bit.
Timing replay_loop(const mjModel* gate_model, const hv::Stage2Inputs& in, bool& same) {
  const ModelCopy m(mj_copyModel(nullptr, gate_model), mj_deleteModel);
  const std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  const double c0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
  const auto t0 = std::chrono::steady_clock::now();
  const auto ok = hv::replay_stage2_inputs(m.get(), d.get(), in);
  const Timing t{seconds_since(t0), cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - c0};
  same = ok.ok() && std::equal(in.qpos_end.begin(), in.qpos_end.end(), d->qpos) &&
         std::equal(in.qvel_end.begin(), in.qvel_end.end(), d->qvel);
  return t;
}

void print_load() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("load average %.2f %.2f %.2f\n", load[0], load[1], load[2]);
}

// Wall and process CPU seconds of run_eval over `cases` with `jobs` threads. The CPU time does not depend
// on what else the machine runs: if 2 jobs cost no more CPU than 1, nothing in the runner serialises or
// contends, and only the load (and the last case's tail) keeps the wall ratio from 2.
Timing eval_time(const hv::Gate& gate, const std::vector<hv::EvalCase>& cases, int jobs) {
  hv::EvalRunOptions o;
  o.jobs = jobs;
  const double c0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = hv::run_eval(gate, cases, o);
  return {seconds_since(t0), cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - c0};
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
  // Alternating 1 and 2 jobs, three times: another process taking a core for a while then hurts both
  // counts alike instead of one of them; each pair's ratio is printed, then the ratio of the best times.
  print_load();
  double best_one = 1e300, best_two = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    const Timing one = eval_time(gate, *cases, 1);
    const Timing two = eval_time(gate, *cases, 2);
    std::printf("eval, %zu windows of %s, run %d: --jobs 1 %.2f s wall (%.2f s CPU), --jobs 2 %.2f s wall "
                "(%.2f s CPU): %.2f× throughput, CPU 2 jobs / 1 job %.2f\n",
                cases->size(), dir.c_str(), rep + 1, one.wall, one.cpu, two.wall, two.cpu, one.wall / two.wall,
                two.cpu / one.cpu);
    best_one = std::min(best_one, one.wall);
    best_two = std::min(best_two, two.wall);
  }
  std::printf("eval throughput, 2 jobs / 1 job (best of 3 each): %.2f×\n", best_one / best_two);
  print_load();
}

}  // namespace

constexpr const char* kUsage =
    "usage: bench_validator [motion] [seconds] [eval_dir] [eval_cases] [gate_config]\n"
    "  motion       a zoo motion (default walk_0.5)\n"
    "  seconds      its length (default 10)\n"
    "  eval_dir     60-fps CSV clips for the eval runner's 1-vs-2-thread part (default ../shared g1_moves)\n"
    "  eval_cases   how many 10-s windows of it; 0 skips that part (default 10)\n"
    "  gate_config  the gate's config file (default config/gate.json): compare two configs with one binary\n";

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const std::string name = argc > 1 ? argv[1] : "walk_0.5";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  const std::string eval_dir = argc > 3 ? argv[3] : HAN_SOURCE_DIR "/../shared/reference/motions/g1_moves";
  const auto eval_cases = static_cast<std::size_t>(argc > 4 ? std::atoi(argv[4]) : 10);
  const std::string config = argc > 5 ? argv[5] : HAN_SOURCE_DIR "/config/gate.json";
  auto loaded = hv::load_gate(HAN_SOURCE_DIR "/robots", "unitree_g1", config);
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
  // Wall and this thread's CPU time, best of 5 each (Gate::run works on the calling thread), the gate and
  // the replay alternated so that a slow spell of a shared host slows both rather than one of them. On a
  // loaded machine the CPU ratio is the one to read: the wall ratio carries whatever the scheduler gave.
  const mjModel* m = gate.robot().model.get();
  hv::Stage2Inputs inputs;
  (void)gate.run(*motion, hv::GateOptions{.assist_budget = std::nullopt, .keep_series = false, .record_inputs = &inputs, .progress = {}});
  const long steps = inputs.steps();
  constexpr int kRepetitions = 5;
  Timing gate_t{1e300, 1e300}, replay_t{1e300, 1e300};
  double sim_s = 0, best_collapse = 1e300;
  bool same = true;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    const double c0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = gate.run(*motion, hv::GateOptions{.assist_budget = std::nullopt, .keep_series = false, .record_inputs = nullptr, .progress = {}});
    keep_best(gate_t, {seconds_since(t0), cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - c0});
    sim_s = r->sim_seconds;
    bool rep_same = false;
    keep_best(replay_t, replay_loop(m, inputs, rep_same));
    same = same && rep_same;
    if (rep < 3) best_collapse = std::min(best_collapse, collapse_loop(m, *motion, gate.robot(), steps));
  }
  const double best_gate = gate_t.wall;
  const double best_replay = replay_t.wall;
  std::printf("motion %s: %.2f s simulated (%ld steps of %.4f s)\n", name.c_str(), sim_s, steps, m->opt.timestep);
  std::printf("gate run (stage 1 + reference + stage 2 + bands): %.3f s wall, real-time factor %.1f\n", best_gate,
              sim_s / best_gate);
  std::printf("bare mj_step replaying the gate's inputs:         %.3f s wall, real-time factor %.1f (%s)\n",
              best_replay, sim_s / best_replay,
              same ? "ends in the gate's final state, bit for bit" : "DIFFERS from the gate's trajectory");
  std::printf("bare mj_step, zero torques (robot collapses):     %.3f s wall, real-time factor %.1f\n", best_collapse,
              sim_s / best_collapse);
  std::printf("gate outside mj_step: %.1f µs per step\n", 1e6 * (best_gate - best_replay) / static_cast<double>(steps));
  std::printf("gate / bare mj_step (same inputs replayed): %.2f× wall, %.2f× CPU (%.3f s / %.3f s)\n",
              best_gate / best_replay, gate_t.cpu / replay_t.cpu, gate_t.cpu, replay_t.cpu);
  std::printf("gate / bare mj_step (old: zero torques, collapse): %.2f×\n", best_gate / best_collapse);
  if (eval_cases > 0) bench_eval_scaling(gate, eval_dir, eval_cases);
  return 0;
}
