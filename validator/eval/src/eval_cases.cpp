// `hanctl eval` inputs: the motion files of a folder, cut into windows, the fakes made from them, labels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <sstream>

#include "han/validator/eval.h"
#include "han/validator/motion_io.h"
#include "han/validator/zoo.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;

std::string window_name(const std::string& stem, double start_s, bool windowed) {
  if (!windowed) return stem;
  char buf[32];
  std::snprintf(buf, sizeof buf, "@%gs", start_s);
  return stem + buf;
}

MotionLimits limits_for(const Robot& robot) {
  MotionLimits limits;
  limits.expected_joints = static_cast<int>(robot.profile.joints.size());
  limits.joint_names = robot.profile.joints;
  return limits;
}

// The fakes of one case. A fake goes through the same checks a submitted motion does, so the NaN fake
// is refused as input (as the gateway's parser would refuse it) rather than run.
void add_fakes(const Robot& robot, const EvalCase& real, std::vector<EvalCase>& out) {
  for (const std::string& kind : fake_kind_names()) {
    EvalCase f;
    f.name = real.name + ":" + kind;
    f.clip = real.clip;
    f.kind = kind;
    f.feasible = false;
    f.start_s = real.start_s;
    auto made = make_fake(robot, kind, real.motion);
    if (!made) {
      f.input_error = made.error();
    } else if (auto checked = validate_motion(std::move(*made), limits_for(robot)); !checked) {
      f.input_error = checked.error();
    } else {
      f.motion = std::move(*checked);
    }
    out.push_back(std::move(f));
  }
}

std::vector<fs::path> motion_files(const fs::path& dir, std::error_code& ec) {
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && (ext == ".csv" || ext == ".json")) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<std::pair<double, Motion>> cut_windows(const Motion& m, double window_s, ShortRemainder remainder) {
  std::vector<std::pair<double, Motion>> out;
  const auto per = static_cast<std::size_t>(std::llround(window_s * m.fps));  // frame intervals per window
  const std::size_t intervals = m.frames.empty() ? 0 : m.frames.size() - 1;
  if (!(window_s > 0) || per < 1 || intervals <= per) {
    out.emplace_back(0.0, m);
    return out;
  }
  // Consecutive windows share their boundary frame; a remainder of at least half a window is kept.
  for (std::size_t first = 0, last = 0; first < intervals; first = last) {
    last = std::min(first + per, intervals);
    if (2 * (last - first) < per) break;
    if (remainder == ShortRemainder::join && 2 * (intervals - last) < per) last = intervals;
    Motion w;
    w.fps = m.fps;
    w.joint_count = m.joint_count;
    w.frames.assign(m.frames.begin() + static_cast<std::ptrdiff_t>(first),
                    m.frames.begin() + static_cast<std::ptrdiff_t>(last + 1));
    out.emplace_back(static_cast<double>(first) / m.fps, std::move(w));
  }
  return out;
}

// `count` of the `n` windows, spread evenly (all when count ≤ 0 or ≥ n).
std::vector<std::size_t> pick_windows(std::size_t n, int count) {
  std::vector<std::size_t> idx;
  const std::size_t k = count <= 0 ? n : std::min(n, static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < k; ++i) idx.push_back(i * n / k);
  return idx;
}

Result<std::map<std::string, bool>> parse_eval_labels(const std::string& text) {
  std::map<std::string, bool> labels;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || (n == 1 && line == "name,label")) continue;
    const auto comma = line.find(',');
    const std::string name = line.substr(0, comma), label = comma == std::string::npos ? "" : line.substr(comma + 1);
    if (name.empty() || (label != "feasible" && label != "infeasible"))
      return make_error("eval_labels_invalid", "line " + std::to_string(n) + ": want name,feasible|infeasible",
                        "labels:" + std::to_string(n));
    labels[name] = label == "feasible";
  }
  return labels;
}

std::vector<EvalCase> load_eval_file(const std::string& path, const Robot& robot, const EvalLoadOptions& options) {
  const fs::path file(path);
  const std::string stem = file.stem().string();
  const auto label = options.labels.find(stem);
  EvalCase base;
  base.clip = stem;
  base.name = stem;
  base.kind = "real";
  base.feasible = label == options.labels.end() || label->second;
  const bool csv = file.extension() == ".csv";
  auto m = read_motion_file(path, std::nullopt, csv ? std::optional<double>(options.csv_fps) : std::nullopt,
                            limits_for(robot));
  if (!m) {
    base.input_error = m.error();
    return {std::move(base)};
  }
  std::vector<EvalCase> cases;
  auto windows = cut_windows(*m, options.window_s);
  for (std::size_t i : pick_windows(windows.size(), options.max_windows)) {
    EvalCase c = base;
    c.name = window_name(stem, windows[i].first, options.window_s > 0);
    c.start_s = windows[i].first;
    c.motion = std::move(windows[i].second);
    cases.push_back(c);
    if (options.fakes) add_fakes(robot, c, cases);
  }
  return cases;
}

Result<std::vector<EvalCase>> load_eval_cases(const std::string& dir, const Robot& robot,
                                              const EvalLoadOptions& options) {
  std::error_code ec;
  const auto files = motion_files(dir, ec);
  if (ec) return make_error("eval_io_error", "cannot list " + dir + ": " + ec.message(), "dir");
  if (files.empty()) return make_error("eval_no_motions", "no .csv or .json motion in " + dir, "dir");
  std::vector<EvalCase> cases;
  for (const fs::path& file : files) {
    auto more = load_eval_file(file.string(), robot, options);
    std::move(more.begin(), more.end(), std::back_inserter(cases));
  }
  return cases;
}

}  // namespace han::validator
