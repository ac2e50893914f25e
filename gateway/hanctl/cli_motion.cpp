// hanctl hash-motion: the SPEC §4.1 episodeHash of a motion file, validated as the gateway would.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "han/validator/motion_io.h"

namespace hanctl {
namespace {

struct HashMotionOptions {
  std::string file;
  std::string format;
  std::optional<double> fps;  // given: passed on as is (0, -1 and NaN are refused, not replaced by 30)
  int joints = 29;
  bool json = false;
};

void run_hash_motion(const HashMotionOptions& o) {
  std::optional<han::validator::MotionFormat> format;
  if (!o.format.empty()) {
    auto f = han::validator::parse_motion_format(o.format);
    if (!f) throw ExitError{2, "--format must be json or csv"};
    format = *f;
  }
  han::validator::MotionLimits limits;
  limits.expected_joints = o.joints;
  auto m = han::validator::read_motion_file(o.file, format, o.fps,
                                            limits);
  if (!m) throw ExitError{1, m.error().code + " at " + m.error().field + ": " + m.error().detail};
  const std::string hash = han::validator::episode_hash(*m).hex();
  if (!o.json) {
    std::cout << hash << "\n";
    return;
  }
  std::cout << "{\"episode_hash\":\"" << hash << "\",\"frames\":" << m->frames.size() << ",\"fps\":" << m->fps
            << ",\"joints\":" << m->joint_count << ",\"contact_flags\":" << (m->has_contacts() ? "true" : "false")
            << "}\n";
}

}  // namespace

void register_motion_commands(CLI::App& app) {
  auto opts = std::make_shared<HashMotionOptions>();
  CLI::App* cmd = app.add_subcommand("hash-motion", "Print the episodeHash (SPEC §4.1) of a motion file");
  cmd->add_option("FILE", opts->file, "Motion file (.json, or .csv in the LAFAN1→G1 convention)")->required();
  cmd->add_option("--format", opts->format, "json or csv (default: by file extension)")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--fps", opts->fps, "Frame rate of a CSV file (default 30); for JSON it must match the file");
  cmd->add_option("--joints", opts->joints, "Expected joint count (the robot's; default 29)");
  cmd->add_flag("--json", opts->json, "Print a JSON object with the hash and the motion's shape");
  cmd->callback([opts] { run_hash_motion(*opts); });
}

}  // namespace hanctl
