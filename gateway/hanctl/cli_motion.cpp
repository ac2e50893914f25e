// hanctl hash-motion: the SPEC §4.1 episodeHash of a motion file, validated as the gateway would.
// hanctl segment: a long episode cut into consecutive segments to submit one by one (docs/validator.md,
// "What the gate should do with a long real episode that stumbles once").
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "han/validator/eval.h"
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

std::optional<han::validator::MotionFormat> format_option(const std::string& name) {
  if (name.empty()) return std::nullopt;
  auto f = han::validator::parse_motion_format(name);
  if (!f) throw ExitError{2, "--format must be json or csv"};
  return *f;
}

han::validator::Motion read_motion(const std::string& file, std::optional<han::validator::MotionFormat> format,
                                   std::optional<double> fps, han::validator::MotionLimits limits) {
  auto m = han::validator::read_motion_file(file, format, fps, limits);
  if (!m) throw ExitError{1, m.error().code + " at " + m.error().field + ": " + m.error().detail};
  return std::move(m).value();
}

void run_hash_motion(const HashMotionOptions& o) {
  han::validator::MotionLimits limits;
  limits.expected_joints = o.joints;
  const auto m = read_motion(o.file, format_option(o.format), o.fps, limits);
  const std::string hash = han::validator::episode_hash(m).hex();
  if (!o.json) {
    std::cout << hash << "\n";
    return;
  }
  std::cout << "{\"episode_hash\":\"" << hash << "\",\"frames\":" << m.frames.size() << ",\"fps\":" << m.fps
            << ",\"joints\":" << m.joint_count << ",\"contact_flags\":" << (m.has_contacts() ? "true" : "false")
            << "}\n";
}

struct SegmentOptions {
  std::string file;
  std::string out;
  double seconds = 30.0;
  std::string format;
  std::optional<double> fps;
  int joints = 29;
  bool json = false;
};

// Every segment is written before anything is printed, and none over an existing file: a second run
// into the same folder fails instead of mixing two cuts.
void run_segment(const SegmentOptions& o) {
  namespace hv = han::validator;
  namespace fs = std::filesystem;
  // CLI::Range lets NaN through (every comparison with it is false).
  if (!(o.seconds >= 1.0 && o.seconds <= 3600.0)) throw ExitError{2, "--seconds must be between 1 and 3600"};
  hv::MotionLimits limits;
  limits.expected_joints = o.joints;
  limits.max_duration_s = 24 * 3600.0;  // the point is episodes longer than the gateway takes; max_bytes bounds it
  const auto in_format = format_option(o.format);
  const hv::Motion m = read_motion(o.file, in_format, o.fps, limits);
  const bool csv = in_format ? *in_format == hv::MotionFormat::csv : fs::path(o.file).extension() == ".csv";
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw ExitError{1, "cannot create " + o.out + ": " + ec.message()};
  nlohmann::json rows = nlohmann::json::array();
  int k = 0;
  for (const auto& [start_s, segment] : hv::cut_windows(m, o.seconds, hv::ShortRemainder::join)) {
    std::ostringstream name;
    name << fs::path(o.file).stem().string() << "_" << std::setw(3) << std::setfill('0') << k++ << (csv ? ".csv" : ".json");
    const fs::path path = fs::path(o.out) / name.str();
    if (fs::exists(path)) throw ExitError{1, path.string() + " exists: segment into an empty folder"};
    std::ofstream f(path, std::ios::binary);
    f << (csv ? hv::write_motion_csv(segment) : hv::write_motion_json(segment));
    if (!f.flush()) throw ExitError{1, "cannot write " + path.string()};
    rows.push_back({{"file", path.string()}, {"start_s", start_s}, {"duration_s", segment.duration_s()},
                    {"frames", segment.frames.size()}, {"episode_hash", hv::episode_hash(segment).hex()}});
  }
  if (o.json) {
    std::cout << rows.dump() << "\n";
    return;
  }
  for (const auto& r : rows) {
    std::cout << r["file"].get<std::string>() << " start " << r["start_s"].get<double>() << " s, "
              << r["duration_s"].get<double>() << " s, " << r["episode_hash"].get<std::string>() << "\n";
  }
}

void register_segment_command(CLI::App& app) {
  auto opts = std::make_shared<SegmentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "segment", "Cut a long episode into consecutive segments (sharing their boundary frame) to submit one by one");
  cmd->add_option("FILE", opts->file, "Motion file (.json, or .csv in the LAFAN1→G1 convention)")->required();
  cmd->add_option("--out", opts->out, "Folder for the segments, FILE's stem + _000, _001, … (created if missing)")
      ->required();
  cmd->add_option("--seconds", opts->seconds,
                  "Segment length (default 30; a remainder under half of it joins the last segment)")
      ->check(CLI::Range(1.0, 3600.0));
  cmd->add_option("--format", opts->format, "json or csv, for input and segments (default: by extension)")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--fps", opts->fps, "Frame rate of a CSV file (default 30); for JSON it must match the file");
  cmd->add_option("--joints", opts->joints, "Expected joint count (the robot's; default 29)");
  cmd->add_flag("--json", opts->json, "Print one JSON array: file, start_s, duration_s, frames, episode_hash");
  cmd->callback([opts] { run_segment(*opts); });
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
  register_segment_command(app);
}

}  // namespace hanctl
