// hanctl hash-motion: the SPEC §4.1 episodeHash of a motion file, validated as the gateway would.
// hanctl segment: a long episode cut into consecutive segments to submit one by one (docs/validator.md,
// "What the gate should do with a long real episode that stumbles once").
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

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

// config/gateway.toml's episodes.max_duration_s, as shipped (a gateway may set another).
constexpr double kDefaultMaxEpisodeS = 300.0;

struct SegmentOptions {
  std::string file;
  std::string out;
  double seconds = 30.0;
  std::string format;
  std::optional<double> fps;
  int joints = 29;
  bool json = false;
};

// What was written; a CSV keeps no frame rate, so the text says it (the hash is of that rate), and a
// segment longer than a default gateway takes is pointed out.
void print_segments(const nlohmann::json& rows, bool as_json) {
  if (as_json) {
    std::cout << rows.dump() << "\n";
    return;
  }
  bool over = false;
  for (const auto& r : rows) {
    const double duration = r["duration_s"].get<double>();
    over = over || duration > kDefaultMaxEpisodeS;
    std::cout << r["file"].get<std::string>() << " start " << r["start_s"].get<double>() << " s, " << duration
              << " s at " << r["fps"].get<double>() << " fps, " << r["episode_hash"].get<std::string>() << "\n";
  }
  if (over)
    std::cerr << "note: a segment is longer than " << kDefaultMaxEpisodeS
              << " s, which a gateway on its default episodes.max_duration_s refuses\n";
}

// The segments' file names: FILE's stem, _ and an index wide enough that they sort in order.
std::vector<std::string> segment_names(const std::string& stem, std::size_t count, const std::string& ext) {
  const int width = std::max<int>(3, static_cast<int>(std::to_string(count > 0 ? count - 1 : 0).size()));
  std::vector<std::string> names;
  for (std::size_t k = 0; k < count; ++k) {
    std::ostringstream name;
    name << stem << "_" << std::setw(width) << std::setfill('0') << k << ext;
    names.push_back(name.str());
  }
  return names;
}

// A new file, never through a link nor over a file that appeared since the names were checked.
void write_new_file(const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw ExitError{1, "cannot create " + path.string() + ": " + std::strerror(errno)};
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  const bool ok = done == text.size() && ::close(fd) == 0;
  if (!ok) throw ExitError{1, "cannot write " + path.string()};
}

// Each segment of an episode as a motion file under `out`. No name may exist yet (a link included): a
// second cut into the same folder fails before writing anything, instead of mixing two cuts.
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
  const auto segments = hv::cut_windows(m, o.seconds, hv::ShortRemainder::join);
  const auto names = segment_names(fs::path(o.file).stem().string(), segments.size(), csv ? ".csv" : ".json");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw ExitError{1, "cannot create " + o.out + ": " + ec.message()};
  for (const auto& name : names) {
    if (fs::exists(fs::symlink_status(fs::path(o.out) / name)))
      throw ExitError{1, (fs::path(o.out) / name).string() + " exists: segment into an empty folder"};
  }
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& [start_s, segment] = segments[k];
    const fs::path path = fs::path(o.out) / names[k];
    write_new_file(path, csv ? hv::write_motion_csv(segment) : hv::write_motion_json(segment));
    rows.push_back({{"file", path.string()}, {"start_s", start_s}, {"duration_s", segment.duration_s()},
                    {"fps", segment.fps}, {"frames", segment.frames.size()},
                    {"episode_hash", hv::episode_hash(segment).hex()}});
  }
  print_segments(rows, o.json);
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
  cmd->add_flag("--json", opts->json, "Print one JSON array: file, start_s, duration_s, fps, frames, episode_hash");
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
