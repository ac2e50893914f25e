// hanctl validate: run the physics gate (SPEC §5) on one motion file and print the verdict.
// Exit 0 whenever the gate ran, whatever the verdict; 1 for unreadable input; 2 for bad options/config.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "han/validator/gate.h"
#include "han/validator/gate_setup.h"
#include "han/validator/motion_io.h"
#include "han/validator/report.h"

namespace hanctl {
namespace {

namespace hv = han::validator;

struct ValidateOptions {
  std::string file;
  std::string format;
  std::optional<double> fps;  // given: passed on as is (0, -1 and NaN are refused, not replaced by 30)
  std::string robot = "unitree_g1";
  std::string robots_dir = HAN_ROBOTS_DIR;
  std::string config = hv::default_gate_config_path();
  std::optional<double> assist;
  bool json = false;
  std::string report;
};

hv::Motion read_input(const ValidateOptions& o, const hv::Robot& robot) {
  std::optional<hv::MotionFormat> format;
  if (!o.format.empty()) format = *hv::parse_motion_format(o.format);
  hv::MotionLimits limits;
  limits.expected_joints = static_cast<int>(robot.profile.joints.size());
  limits.joint_names = robot.profile.joints;
  auto m = hv::read_motion_file(o.file, format, o.fps, limits);
  if (!m) throw ExitError{1, "cannot read motion " + o.file + ": " + describe(m.error())};
  return std::move(*m);
}

void print_human(const hv::GateResult& r) {
  std::printf("survived %s, tracked %.2f of %.2f s, band %d (%s)\n", r.survived ? "yes" : "no", r.tracked_s,
              r.duration_s, han::validator::band_number(r.band), r.band_name.c_str());
  std::printf("mpjpe %.1f mm (world %.1f), foot skate %.2f cm/s, residual %.3f/%.3f m·g, assist %.3f/%.3f m·g "
              "(budget %.2f)\n",
              r.mpjpe_mm, r.world_mpjpe_mm, r.foot_skate_cm_s, r.residual_g_mean, r.residual_g_peak, r.assist_g_mean,
              r.assist_g_peak, r.assist_budget);
  for (const auto& why : r.reasons) std::printf("  reason: %s\n", why.text().c_str());
  std::printf("episode %s\nvalidator %s\nsim %.2f s in %.2f s wall\n", r.episode_hash.hex().c_str(),
              r.validator_id.hex().c_str(), r.sim_seconds, r.wall_seconds);
}

void run_validate(const ValidateOptions& o) {
  const auto gate = take(hv::load_gate(o.robots_dir, o.robot, o.config), 2);
  if (o.assist && !(*o.assist >= 0 && *o.assist <= 10)) throw ExitError{2, "--assist must be in [0, 10]"};
  const hv::Robot* robot = &gate.robot();
  const hv::Motion motion = read_input(o, *robot);
  hv::GateOptions go;
  go.assist_budget = o.assist;
  go.keep_series = !o.report.empty();
  bool line_open = false;  // ended once the run returns, also after a fall (simulated < duration)
  go.progress = [&line_open](double simulated_s, double duration_s) {  // stderr: stdout keeps the verdict
    std::fprintf(stderr, "\rvalidate: simulated %.0f/%.0f s", simulated_s, duration_s);
    std::fflush(stderr);
    line_open = true;
  };
  auto r = gate.run(motion, go);
  if (line_open) std::fputc('\n', stderr);
  if (!r) throw ExitError{1, "gate could not run: " + describe(r.error())};
  if (!o.report.empty()) {
    take(hv::write_report(*r, robot->profile.joints, o.report), 1);
  }
  if (o.json) {
    std::cout << hv::to_json(*r).dump() << "\n";
  } else {
    print_human(*r);
  }
}

}  // namespace

void register_validate_commands(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Run the physics gate (two stages, bands) on a motion file");
  cmd->add_option("FILE", o->file, "Motion file (.json, or .csv in the LAFAN1→G1 convention)")->required();
  cmd->add_option("--format", o->format, "json or csv (default: by file extension)")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--fps", o->fps, "Frame rate of a CSV file (default 30); for JSON it must match the file");
  cmd->add_option("--robot", o->robot, "Robot profile under the robots folder (default unitree_g1)");
  cmd->add_option("--robots-dir", o->robots_dir, "Robots folder (default: the project's robots/)");
  cmd->add_option("--config", o->config, "Gate config (default: the project's config/gate.json)");
  cmd->add_option("--assist", o->assist, "Assist budget B in m·g (overrides the config; 0 = pure physics)");
  cmd->add_flag("--json", o->json, "Print one JSON object with every metric and the verdict");
  cmd->add_option("--report", o->report, "Folder for series.csv (per-frame series) and series.svg (plots)");
  cmd->callback([o] { run_validate(*o); });
}

}  // namespace hanctl
