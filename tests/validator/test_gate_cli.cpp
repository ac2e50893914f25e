// hanctl validate, run as a child process: the JSON object has every required key and agrees with the
// library, --assist changes the budget and the validatorId, --report writes the CSV and the SVG, and
// unreadable input exits non-zero with a message naming the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_run.h"
#include "han/validator/motion_io.h"
#include "han/validator/zoo.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;

using han::test::CliRun;
using han::test::slurp;

class ValidateCli : public han::test::ScratchDirTest {
 protected:
  CliRun run(const std::string& args) { return han::test::run_cli(HANCTL, "validate " + args, dir_); }
};

TEST_F(ValidateCli, JsonHasEveryFieldAndMatchesTheLibrary) {
  const Motion stand = testing::feasible("stand", 2.0);
  const fs::path csv = dir_ / "stand.csv";
  std::ofstream(csv) << write_motion_csv(stand);
  const CliRun r = run(csv.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"survived", "tracked_s", "mpjpe_mm", "foot_skate_cm_s", "residual_g_mean", "residual_g_peak",
                        "assist_g_mean", "assist_g_peak", "band", "band_name", "reasons", "episode_hash",
                        "validator_id", "sim_seconds", "wall_seconds"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  auto lib = testing::default_gate().run(parse_motion_csv(write_motion_csv(stand), 30, MotionLimits{}).value());
  ASSERT_TRUE(lib.ok());
  EXPECT_EQ(j.at("episode_hash"), lib->episode_hash.hex());
  EXPECT_EQ(j.at("validator_id"), lib->validator_id.hex());
  EXPECT_EQ(j.at("mpjpe_mm").get<double>(), lib->mpjpe_mm);
  EXPECT_EQ(j.at("band").get<int>(), band_number(lib->band));
  EXPECT_TRUE(j.at("survived").get<bool>());

  const CliRun pure = run(csv.string() + " --json --assist 0");
  ASSERT_EQ(pure.code, 0) << pure.err;
  const auto jp = nlohmann::json::parse(pure.out);
  EXPECT_EQ(jp.at("assist_budget_g").get<double>(), 0.0);
  EXPECT_EQ(jp.at("assist_g_peak").get<double>(), 0.0);
  EXPECT_NE(jp.at("validator_id"), j.at("validator_id"));
}

// Progress on long work (SPEC §9): stage 2 reports each simulated second on stderr, stdout keeps only
// the verdict.
TEST_F(ValidateCli, ProgressGoesToStderrOncePerSimulatedSecond) {
  const fs::path csv = dir_ / "stand.csv";
  std::ofstream(csv) << write_motion_csv(testing::feasible("stand", 3.0));
  const CliRun r = run(csv.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  for (const char* line : {"\rvalidate: simulated 0/3 s", "\rvalidate: simulated 1/3 s", "\rvalidate: simulated 2/3 s",
                           "\rvalidate: simulated 3/3 s\n"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << " not in " << r.err;
  }
  // A run that falls ends its line too (before, only a run that reached the end did).
  const fs::path fall = dir_ / "walk.csv";
  std::ofstream(fall) << write_motion_csv(make_time_warp(testing::feasible("walk_0.5", 10.0), 5.0));  // falls
  const CliRun pure = run(fall.string() + " --json --assist 0");
  ASSERT_EQ(pure.code, 0) << pure.err;
  ASSERT_FALSE(nlohmann::json::parse(pure.out).at("survived").get<bool>()) << pure.out;
  ASSERT_FALSE(pure.err.empty());
  EXPECT_EQ(pure.err.back(), '\n') << pure.err;
  EXPECT_EQ(std::count(pure.err.begin(), pure.err.end(), '\n'), 1) << pure.err;
}

TEST_F(ValidateCli, ReportWritesSeriesCsvAndSvg) {
  const fs::path json = dir_ / "stand.json";
  std::ofstream(json) << write_motion_json(testing::feasible("stand", 1.0));
  const CliRun r = run(json.string() + " --report " + (dir_ / "rep").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("band"), std::string::npos);
  const std::string csv = slurp(dir_ / "rep" / "series.csv");
  EXPECT_EQ(csv.rfind("t,mpjpe_mm", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 32);  // header + 31 frames
  EXPECT_NE(slurp(dir_ / "rep" / "series.svg").find("<polyline"), std::string::npos);
}

TEST_F(ValidateCli, UnreadableInputExitsNonZero) {
  const fs::path bad = dir_ / "bad.csv";
  std::ofstream(bad) << "0,0,0.8,0,0,0,1,0.1\n0,0,0.8,0,0,0,1,0.1\n";
  const CliRun r = run(bad.string() + " --json");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("motion_column_count"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  const CliRun missing = run((dir_ / "nope.csv").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("motion_io_error"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace han::validator
