// hanctl zoo: writes the labelled motion zoo (SPEC §5.3) — every feasible motion and every fake — as
// motion files plus labels.json, so the gate (and anyone else) can be judged on it.
// hanctl fake: applies one of the zoo's fake transforms to any motion file (to make fakes of other data).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "han/validator/motion_io.h"
#include "han/validator/robot.h"
#include "han/validator/zoo.h"

namespace hanctl {
namespace {

struct ZooOptions {
  std::string out;
  std::string format = "csv";
  std::string robot = "unitree_g1";
  std::string robots_dir = HAN_ROBOTS_DIR;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw ExitError{1, "cannot write " + path.string()};
}

void run_zoo(const ZooOptions& o) {
  namespace hv = han::validator;
  auto format = hv::parse_motion_format(o.format);
  if (!format) throw ExitError{2, "--format must be json or csv"};
  auto robot = hv::load_robot(o.robots_dir, o.robot);
  if (!robot) throw ExitError{1, robot.error().code + " at " + robot.error().field + ": " + robot.error().detail};
  std::cerr << "generating the zoo for " << o.robot << "…\n";
  auto zoo = hv::make_zoo(*robot);
  if (!zoo) throw ExitError{1, zoo.error().code + " at " + zoo.error().field + ": " + zoo.error().detail};
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw ExitError{1, "cannot create " + o.out + ": " + ec.message()};
  nlohmann::json labels = nlohmann::json::array();
  const std::string ext = *format == hv::MotionFormat::csv ? ".csv" : ".json";
  for (const auto& z : *zoo) {
    const std::string file = z.name + ext;
    // The NaN fake is written as text (CSV "nan", JSON null) so that readers must refuse it.
    write_text(std::filesystem::path(o.out) / file, *format == hv::MotionFormat::csv
                                                        ? hv::write_motion_csv(z.motion)
                                                        : hv::write_motion_json(z.motion, robot->profile.joints));
    labels.push_back({{"name", z.name},
                      {"label", z.feasible ? "feasible" : "fake"},
                      {"description", z.description},
                      {"file", file},
                      {"fps", z.motion.fps},
                      {"frames", z.motion.frames.size()},
                      {"source", z.source},
                      {"invalid_input", z.invalid_input}});
  }
  write_text(std::filesystem::path(o.out) / "labels.json", labels.dump(2) + "\n");
  std::cout << "wrote " << zoo->size() << " motions and labels.json to " << o.out << "\n";
}

struct FakeOptions {
  std::string kind;
  std::string file;
  std::string out;
  std::string format;
  std::optional<double> fps;  // given: passed on as is (0, -1 and NaN are refused, not replaced by 30)
  int joints = 29;
  std::string robot = "unitree_g1";
  std::string robots_dir = HAN_ROBOTS_DIR;
};

void run_fake(const FakeOptions& o) {
  namespace hv = han::validator;
  std::optional<hv::MotionFormat> format;
  if (!o.format.empty()) {
    auto f = hv::parse_motion_format(o.format);
    if (!f) throw ExitError{2, "--format must be json or csv"};
    format = *f;
  }
  hv::MotionLimits limits;
  limits.expected_joints = o.joints;  // a CSV row's contact columns are only told apart by the joint count
  auto m = hv::read_motion_file(o.file, format, o.fps, limits);
  if (!m) throw ExitError{1, "cannot read motion " + o.file + ": " + m.error().code + " at " + m.error().field};
  auto robot = hv::load_robot(o.robots_dir, o.robot);
  if (!robot) throw ExitError{1, robot.error().code + " at " + robot.error().field + ": " + robot.error().detail};
  auto fake = hv::make_fake(*robot, o.kind, *m);
  if (!fake) throw ExitError{1, fake.error().code + ": " + fake.error().detail};
  const hv::MotionFormat out_format =
      format ? *format : (std::filesystem::path(o.out).extension() == ".csv" ? hv::MotionFormat::csv : hv::MotionFormat::json);
  write_text(o.out, out_format == hv::MotionFormat::csv ? hv::write_motion_csv(*fake) : hv::write_motion_json(*fake));
  std::cout << "wrote " << o.kind << " fake of " << o.file << " to " << o.out << "\n";
}

void register_fake_command(CLI::App& app) {
  auto opts = std::make_shared<FakeOptions>();
  CLI::App* cmd = app.add_subcommand("fake", "Apply one of the zoo's fake transforms (docs/zoo.md) to a motion file");
  cmd->add_option("KIND", opts->kind, "The fake")->required()->check(CLI::IsMember(han::validator::fake_kind_names()));
  cmd->add_option("FILE", opts->file, "Source motion (.json, or .csv in the LAFAN1→G1 convention)")->required();
  cmd->add_option("--out", opts->out, "Output file (.csv or .json; the format follows --format or the extension)")
      ->required();
  cmd->add_option("--format", opts->format, "json or csv, for both files (default: by extension)")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--fps", opts->fps, "Frame rate of a CSV source (default 30)");
  cmd->add_option("--joints", opts->joints, "The robot's joint count (default 29)");
  cmd->add_option("--robot", opts->robot, "Robot profile, for knee_hyperextension's joint limits (default unitree_g1)");
  cmd->add_option("--robots-dir", opts->robots_dir, "Robots folder (default: the bundled robots/)");
  cmd->callback([opts] { run_fake(*opts); });
}

}  // namespace

void register_zoo_commands(CLI::App& app) {
  auto opts = std::make_shared<ZooOptions>();
  CLI::App* cmd = app.add_subcommand("zoo", "Write the labelled motion zoo (feasible motions and fakes) and labels.json");
  cmd->add_option("--out", opts->out, "Output folder (created if missing)")->required();
  cmd->add_option("--format", opts->format, "csv (LAFAN1→G1 convention, 30 fps, contact columns) or json")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--robot", opts->robot, "Robot profile name under the robots folder (default unitree_g1)");
  cmd->add_option("--robots-dir", opts->robots_dir, "Robots folder (default: the bundled robots/)");
  cmd->callback([opts] { run_zoo(*opts); });
  register_fake_command(app);
}

}  // namespace hanctl
