// Motion readers on hostile input (issue 9, defects 9, 10, 12, 13): duplicate keys, CSV and JSON agreeing
// on numbers beyond a double, fps that is not a frame rate, paths that are not files, and reading that
// stops as soon as the motion cannot pass.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "han/validator/motion_io.h"
#include "test_motion_util.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;
using testing::synthetic_motion;

void expect_refusal(const Result<Motion>& r, const std::string& code, const std::string& field) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, code) << r.error().detail;
  EXPECT_EQ(r.error().field, field);
}

std::string replace_first(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return text.replace(p, from.size(), to);
}

TEST(MotionHostile, JsonDuplicateKeysAreRefused) {
  const std::string text = write_motion_json(synthetic_motion(3));
  expect_refusal(parse_motion_json(replace_first(text, "\"fps\":30.0", "\"fps\":30.0,\"fps\":60"), {}),
               "motion_duplicate_key", "fps");
  expect_refusal(parse_motion_json(replace_first(text, "\"joints\":[", "\"joints\":[],\"joints\":["), {}),
               "motion_duplicate_key", "frames[0].joints");
  expect_refusal(parse_motion_json(replace_first(text, "{\"fps\"", "{\"x\":{\"a\":1,\"a\":2},\"fps\""), {}),
               "motion_duplicate_key", "a");
  EXPECT_TRUE(parse_motion_json(replace_first(text, "{\"fps\"", "{\"x\":{\"a\":[{}],\"b\":null},\"fps\""), {}).ok());
}

MotionLimits joints30() {
  MotionLimits lim;
  lim.expected_joints = 30;
  return lim;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (auto p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size())) text.replace(p, from.size(), to);
  return text;
}

TEST(MotionHostile, CsvAndJsonAgreeBeyondADoublesRange) {
  // Underflow is the nearest double (0 for 1e-400, a subnormal for 4e-320) in both; overflow is an error in both.
  const Motion m = synthetic_motion(3);
  for (const std::string& cell : std::vector<std::string>{"1e-400", "-1e-400", "4e-320", "1e400"}) {
    auto json = parse_motion_json(replace_all(write_motion_json(m), "\"joints\":[", "\"joints\":[" + cell + ","),
                                  joints30());
    auto csv = parse_motion_csv(replace_all(write_motion_csv(m), "\n", "," + cell + "\n"), 30, joints30());
    const double expect = std::strtod(cell.c_str(), nullptr);
    if (!std::isfinite(expect)) {
      ASSERT_FALSE(json.ok());
      ASSERT_FALSE(csv.ok());
      EXPECT_EQ(json.error().code, "motion_non_finite");
      EXPECT_EQ(csv.error().code, "motion_non_finite");
      EXPECT_EQ(json.error().field, "frames[0].joints[0]");
      EXPECT_EQ(csv.error().field, "row 1, column 37");
      continue;
    }
    ASSERT_TRUE(json.ok()) << cell << " " << json.error().code;
    ASSERT_TRUE(csv.ok()) << cell << " " << csv.error().code;
    EXPECT_EQ(json->frames[0].joints[0], expect) << cell;
    EXPECT_EQ(csv->frames[0].joints[29], expect) << cell;
    EXPECT_EQ(std::signbit(json->frames[0].joints[0]), std::signbit(csv->frames[0].joints[29])) << cell;
  }
}

TEST(MotionHostile, FpsThatIsNotAFrameRateIsRefused) {
  const Motion m = synthetic_motion(3);
  for (double fps : {0.0, -30.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    expect_refusal(parse_motion_csv(write_motion_csv(m), fps, {}), "motion_bad_fps", "fps");
  const fs::path dir = fs::temp_directory_path() / ("han_fps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.csv") << write_motion_csv(m);
  std::ofstream(dir / "m.json") << write_motion_json(m);
  for (double fps : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    expect_refusal(read_motion_file((dir / "m.csv").string(), std::nullopt, fps, {}), "motion_bad_fps", "fps");
    expect_refusal(read_motion_file((dir / "m.json").string(), std::nullopt, fps, {}), "motion_bad_fps", "fps");
  }
  expect_refusal(read_motion_file((dir / "m.json").string(), std::nullopt, 60.0, {}), "motion_bad_fps", "fps");
  EXPECT_TRUE(read_motion_file((dir / "m.json").string(), std::nullopt, 30.0, {}).ok());
  fs::remove_all(dir);
}

TEST(MotionHostile, DirectoriesAndFifosAreNotRegularFiles) {
  const fs::path dir = fs::temp_directory_path() / ("han_notfile_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub.json");
  ASSERT_EQ(::mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  // A FIFO with no writer must not block the reader.
  for (const char* name : {"sub.json", "pipe.csv"})
    expect_refusal(read_motion_file((dir / name).string(), std::nullopt, std::nullopt, {}), "motion_io_error",
                 (dir / name).string());
  auto r = read_motion_file((dir / "sub.json").string(), std::nullopt, std::nullopt, {});
  EXPECT_EQ(r.error().detail, "not a regular file");
  fs::remove_all(dir);
}

TEST(MotionHostile, ReadingStopsAtTheFrameBound) {
  // 601 s at 1 fps·240 fps bound: the JSON reader stops at max_duration_s·max_fps + 1 frames.
  MotionLimits lim;
  lim.max_duration_s = 1;
  lim.max_fps = 10;
  lim.min_fps = 10;
  std::string frames;
  const std::string frame = R"({"root_pos":[0,0,0.8],"root_quat_wxyz":[1,0,0,0],"joints":[]},)";
  for (int i = 0; i < 12; ++i) frames += frame;
  frames.pop_back();
  lim.expected_joints = 0;
  expect_refusal(parse_motion_json("{\"fps\":10,\"frames\":[" + frames + "]}", lim), "motion_too_long", "frames");
  lim.expected_joints = 2;
  expect_refusal(parse_motion_json(R"({"fps":10,"frames":[{"root_pos":[0,0,0.8],"root_quat_wxyz":[1,0,0,0],)"
                                 R"("joints":[1,2,3,4,5]}]})",
                                 lim),
               "motion_joint_count", "frames[0].joints");
}

TEST(MotionHostile, ParseErrorsDoNotQuoteTheInput) {
  auto r = parse_motion_json("correct-horse-battery-staple", {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().detail.find("corr"), std::string::npos) << r.error().detail;
  r = parse_motion_csv("correct,horse\n", 30, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().detail.find("corr"), std::string::npos) << r.error().detail;
}

// Found by fuzz_motion_csv (tests/fuzz/corpus/motion_csv/finding_renormalise_twice.csv): a quaternion
// renormalised once was 4.4e-16 from unit norm, renormalised again when the written motion was read back,
// and the episodeHash changed. Validation must be idempotent.
TEST(MotionHostile, RenormalisedQuaternionKeepsItsBitsWhenReadBack) {
  Motion m = synthetic_motion(3);
  m.frames[2].root_quat_wxyz = {0.9999944444495885, 0, 0, 0.0033333271604972566};  // ‖q‖² − 1 = 1.6e-11
  auto once = validate_motion(m, {});
  ASSERT_TRUE(once.ok());
  auto csv = parse_motion_csv(write_motion_csv(*once), 30, {});
  auto json = parse_motion_json(write_motion_json(*once), {});
  ASSERT_TRUE(csv.ok());
  ASSERT_TRUE(json.ok());
  EXPECT_EQ(episode_hash(*csv), episode_hash(*once));
  EXPECT_EQ(episode_hash(*json), episode_hash(*once));
}

}  // namespace
}  // namespace han::validator
