// hanctl zoo, run as a user would (a child process): every zoo motion written with its label, files that
// the readers accept (except the NaN fake, which they must refuse), and clean errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "han/validator/motion_io.h"

namespace fs = std::filesystem;

namespace {

using han::test::slurp;

class CliZoo : public han::test::ScratchDirTest {
 protected:
  int hanctl(const std::string& args) { return han::test::run_cli(HANCTL, args, dir_).code; }
};

TEST_F(CliZoo, WritesEveryMotionWithItsLabel) {
  const fs::path out = dir_ / "zoo";
  ASSERT_EQ(hanctl("zoo --out '" + out.string() + "' --format csv"), 0) << slurp(dir_ / "stderr");
  const auto labels = nlohmann::json::parse(slurp(out / "labels.json"));
  ASSERT_TRUE(labels.is_array());
  int feasible = 0, fakes = 0, refused = 0;
  han::validator::MotionLimits limits;
  for (const auto& l : labels) {
    const std::string label = l.at("label");
    ASSERT_TRUE(label == "feasible" || label == "fake") << label;
    (label == "feasible" ? feasible : fakes)++;
    EXPECT_FALSE(l.at("description").get<std::string>().empty());
    auto m = han::validator::parse_motion_csv(slurp(out / l.at("file").get<std::string>()), 30.0, limits);
    EXPECT_EQ(m.ok(), !l.at("invalid_input").get<bool>()) << l.at("name");
    if (!m.ok()) {
      ++refused;
      EXPECT_EQ(m.error().code, "motion_non_finite");
    } else {
      EXPECT_EQ(m->frames.size(), l.at("frames").get<std::size_t>());
    }
  }
  EXPECT_EQ(feasible, 13);
  EXPECT_GE(fakes, 13);
  EXPECT_EQ(refused, 1);
}

TEST_F(CliZoo, JsonFormatAndErrors) {
  const fs::path out = dir_ / "zoo";
  ASSERT_EQ(hanctl("zoo --out '" + out.string() + "' --format json"), 0) << slurp(dir_ / "stderr");
  auto walk = han::validator::parse_motion_json(slurp(out / "walk_0.5.json"), han::validator::MotionLimits{});
  ASSERT_TRUE(walk.ok()) << walk.error().code;
  EXPECT_TRUE(walk->has_contacts());
  EXPECT_NE(hanctl("zoo --out '" + out.string() + "' --format xml"), 0);
  EXPECT_NE(hanctl("zoo"), 0);
  EXPECT_NE(hanctl("zoo --out '" + out.string() + "' --robot no_such_robot"), 0);
  EXPECT_NE(slurp(dir_ / "stderr").find("robot"), std::string::npos);
  EXPECT_EQ(hanctl("zoo --help"), 0);
}

TEST_F(CliZoo, FakeAppliesATransformToAnyMotionFile) {
  const fs::path out = dir_ / "zoo";
  ASSERT_EQ(hanctl("zoo --out '" + out.string() + "'"), 0) << slurp(dir_ / "stderr");
  han::validator::MotionLimits limits;
  const fs::path lifted = dir_ / "lifted.csv";
  ASSERT_EQ(hanctl("fake floating '" + (out / "stand.csv").string() + "' --out '" + lifted.string() + "'"), 0)
      << slurp(dir_ / "stderr");
  auto src = han::validator::parse_motion_csv(slurp(out / "stand.csv"), 30.0, limits);
  auto fake = han::validator::parse_motion_csv(slurp(lifted), 30.0, limits);
  ASSERT_TRUE(src.ok() && fake.ok());
  ASSERT_EQ(src->frames.size(), fake->frames.size());
  EXPECT_NEAR(fake->frames[105].root_pos[2] - src->frames[105].root_pos[2], 0.3, 1e-9);
  EXPECT_EQ(fake->frames[105].joints, src->frames[105].joints);
  const fs::path warped = dir_ / "warped.json";
  ASSERT_EQ(hanctl("fake timewarp5 '" + (out / "walk_0.5.csv").string() + "' --out '" + warped.string() + "'"), 0);
  auto w = han::validator::parse_motion_json(slurp(warped), limits);
  ASSERT_TRUE(w.ok()) << w.error().code;
  EXPECT_EQ(w->frames.size(), 61U);
  const fs::path nan = dir_ / "nan.csv";
  ASSERT_EQ(hanctl("fake nan '" + (out / "walk_0.5.csv").string() + "' --out '" + nan.string() + "'"), 0);
  EXPECT_FALSE(han::validator::parse_motion_csv(slurp(nan), 30.0, limits).ok());
  EXPECT_NE(hanctl("fake levitate '" + (out / "stand.csv").string() + "' --out '" + nan.string() + "'"), 0);
  EXPECT_NE(hanctl("fake floating '" + (dir_ / "missing.csv").string() + "' --out '" + nan.string() + "'"), 0);
  // A frame rate that is not a positive number is refused, not replaced by 30 (issue 9, defect 9).
  for (const char* fps : {"0", "-1", "nan"})
    EXPECT_NE(hanctl("fake floating '" + (out / "stand.csv").string() + "' --fps " + fps + " --out '" + nan.string() + "'"), 0)
        << fps;
  EXPECT_EQ(hanctl("fake --help"), 0);
}

}  // namespace
