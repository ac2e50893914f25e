// hanctl eval: the gate on every motion of a folder (windows, fakes), on all cores, with the per-clip
// table, the confusion matrix and the reasons by code (the tables in docs/validator.md). The logic is
// validator/eval.h; this file reads the options and prints.
// Exit 0 whenever the evaluation ran, whatever the verdicts; 1 for unreadable input; 2 for bad options.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "commands.h"
#include "han/validator/eval.h"
#include "han/validator/gate.h"

namespace hanctl {
namespace {

namespace hv = han::validator;

struct EvalOptions {
  std::string dir;
  double fps = 30;
  std::string labels;
  std::optional<double> assist;
  int jobs = 0;
  bool json = false;
  std::string csv;
  double window_s = 0;
  int max_windows = 0;
  bool fakes = false;
  bool rows = false;
  bool distributions = false;
  bool stage1_only = false;
  std::string robot = "unitree_g1";
  std::string robots_dir = HAN_ROBOTS_DIR;
  std::string config = hv::default_gate_config_path();
};

// A one-line bar redrawn in place on stderr.
void draw_progress(std::size_t done, std::size_t total, double elapsed_s) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu cases  %.0f s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), ' ').c_str(), done, total, elapsed_s);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

hv::EvalLoadOptions load_options(const EvalOptions& o) {
  hv::EvalLoadOptions lo;
  lo.csv_fps = o.fps;
  lo.window_s = o.window_s;
  lo.max_windows = o.max_windows;
  lo.fakes = o.fakes;
  if (!o.labels.empty()) {
    lo.labels = take(hv::parse_eval_labels(read_input(o.labels)), 1);
  }
  return lo;
}

// --stage1-only: stage 1's check values and residuals of every case, no simulation (for calibrating the
// thresholds on large sets quickly); only the distributions are printed.
void write_csv(const std::string& path, const std::vector<hv::EvalRow>& rows) {
  if (path.empty()) return;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << hv::eval_rows_csv(rows);
  if (!f) throw ExitError{1, "cannot write " + path};
}

void print_stage1_distributions(const hv::Gate& gate, const std::vector<hv::EvalCase>& cases, const std::string& csv) {
  const auto rows = hv::run_eval_stage1(gate, cases, [](std::size_t done, std::size_t total) {
    draw_progress(done, total, 0);
  });
  write_csv(csv, rows);
  std::cout << hv::format_check_distributions(rows, gate.config().bands);
}

void run_eval_command(const EvalOptions& o) {
  if (!(o.fps >= 10 && o.fps <= 240)) throw ExitError{2, "--fps must be in [10, 240]"};
  if (o.assist && !(*o.assist >= 0 && *o.assist <= 10)) throw ExitError{2, "--assist must be in [0, 10]"};
  if (!(o.window_s >= 0)) throw ExitError{2, "--window must be ≥ 0"};
  const auto robot = take(hv::load_robot(o.robots_dir, o.robot), 2, "cannot load robot " + o.robot);
  const auto config = take(hv::load_gate_config(o.config), 2, "bad gate config");
  const auto gate = take(hv::Gate::create(robot, config), 2);
  const auto cases = take(hv::load_eval_cases(o.dir, robot, load_options(o)), 1);

  if (o.stage1_only) return print_stage1_distributions(gate, cases, o.csv);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  hv::EvalRunOptions ro;
  ro.assist_budget = o.assist;
  ro.jobs = o.jobs;
  ro.progress = [&](std::size_t done, std::size_t total) { draw_progress(done, total, elapsed()); };
  const auto rows = hv::run_eval(gate, cases, ro);
  const double wall = elapsed();
  const auto summary = hv::summarize_eval(rows);
  double sim_s = 0;
  for (const auto& r : rows) sim_s += r.tracked_s;
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // CPU time beside wall time: on a shared machine the wall time says little about the scaling.
  rusage use{};
  getrusage(RUSAGE_SELF, &use);
  const double cpu = static_cast<double>(use.ru_utime.tv_sec + use.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(use.ru_utime.tv_usec + use.ru_stime.tv_usec);
  std::fprintf(stderr, "%zu cases, %.1f s simulated in %.2f s wall (%.2f s CPU) on %d jobs: %.2f cases/s\n",
               rows.size(), sim_s, wall, cpu, jobs, wall > 0 ? static_cast<double>(rows.size()) / wall : 0.0);

  write_csv(o.csv, rows);
  if (o.json) {
    std::cout << hv::eval_json(rows, summary).dump() << "\n";
    return;
  }
  if (o.rows) std::cout << hv::format_eval_rows(rows) << "\n";
  std::cout << hv::format_eval_tables(summary);
  if (o.distributions) std::cout << "\n" << hv::format_check_distributions(rows, gate.config().bands);
}

}  // namespace

void register_eval_commands(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Run the gate on every motion of a folder: per-clip table, confusion matrix");
  cmd->add_option("DIR", o->dir, "Folder of motion files (.csv in the LAFAN1→G1 convention, .json)")->required();
  cmd->add_option("--fps", o->fps, "Frame rate of the CSV files (default 30; g1_moves is 60)");
  cmd->add_option("--labels", o->labels, "CSV of name,feasible|infeasible by file stem (default: all feasible)");
  cmd->add_option("--assist", o->assist, "Assist budget B in m·g (overrides the config; 0 = pure physics)");
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", o->json, "Print one JSON object: every row and the summary");
  cmd->add_option("--csv", o->csv, "Also write one CSV row per case to this file");
  cmd->add_option("--window", o->window_s, "Cut each clip into consecutive windows of this many seconds");
  cmd->add_option("--max-windows", o->max_windows, "At most this many windows per clip, spread evenly (default all)")
      ->check(CLI::Range(0, 100000));
  cmd->add_flag("--fakes", o->fakes, "Also evaluate every fake (hanctl fake kinds) made from each clip or window");
  cmd->add_flag("--rows", o->rows, "Also print one line per case");
  cmd->add_flag("--distributions", o->distributions,
                "Also print the stage-1 check values: feasible percentiles, each fake kind's median");
  cmd->add_flag("--stage1-only", o->stage1_only, "Run stage 1 alone and print only those distributions (fast; --csv writes its rows)");
  cmd->add_option("--robot", o->robot, "Robot profile under the robots folder (default unitree_g1)");
  cmd->add_option("--robots-dir", o->robots_dir, "Robots folder (default: the project's robots/)");
  cmd->add_option("--config", o->config, "Gate config (default: the project's config/gate.json)");
  cmd->callback([o] { run_eval_command(*o); });
}

}  // namespace hanctl
