// hanctl hash-motion, run as a child process: the hash it prints equals the library's, JSON and CSV
// agree, and unreadable input exits non-zero with the error code on stderr.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "han/validator/motion_io.h"
#include "test_motion_util.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;

using han::test::CliRun;
using han::test::slurp;

class HashMotionCli : public han::test::ScratchDirTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  CliRun run(const std::string& args) { return han::test::run_cli(HANCTL, "hash-motion " + args, dir_); }
};

TEST_F(HashMotionCli, PrintsTheEpisodeHashForJsonAndCsv) {
  const Motion m = validate_motion(testing::synthetic_motion(20, 29, 30, true), {}).value();
  const std::string want = episode_hash(m).hex() + "\n";
  const fs::path json = write("m.json", write_motion_json(m));
  const fs::path csv = write("m.csv", write_motion_csv(m));
  const CliRun a = run(json.string()), b = run(csv.string());
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, want);
  EXPECT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.out, want);
  // --format overrides the extension; --fps changes a CSV's frame rate and so its hash.
  const fs::path txt = write("m.txt", write_motion_csv(m));
  EXPECT_EQ(run("--format csv " + txt.string()).out, want);
  const CliRun fast = run("--fps 60 " + csv.string());
  EXPECT_EQ(fast.code, 0);
  EXPECT_NE(fast.out, want);
  const CliRun js = run("--json " + json.string());
  EXPECT_NE(js.out.find("\"episode_hash\":\"" + episode_hash(m).hex() + "\""), std::string::npos) << js.out;
}

TEST_F(HashMotionCli, BadInputExitsNonZeroNamingThePlace) {
  Motion m = testing::synthetic_motion(5);
  std::string csv = write_motion_csv(validate_motion(m, {}).value());
  csv.replace(csv.find(','), 1, ",nan,");  // row 1 gets 37 columns… and a NaN
  CliRun r = run(write("bad.csv", csv).string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("motion_non_finite at row 1, column 2"), std::string::npos) << r.err;
  r = run((dir_ / "missing.json").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("motion_io_error"), std::string::npos) << r.err;
  r = run("--fps 50 " + write("m.json", write_motion_json(validate_motion(m, {}).value())).string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("motion_bad_fps"), std::string::npos) << r.err;
}

// Issue 9, defects 9 and 12: --fps 0, -1 or nan is an error (it was silently 30), for CSV and JSON; a
// directory or FIFO is "not a regular file" (it was "above the size limit", or blocked on the FIFO).
TEST_F(HashMotionCli, FpsAndPathsThatCannotBeAMotion) {
  const Motion m = validate_motion(testing::synthetic_motion(5), {}).value();
  const std::string csv = write("m.csv", write_motion_csv(m)).string();
  const std::string json = write("m.json", write_motion_json(m)).string();
  for (const char* fps : {"0", "-1", "nan"}) {
    for (const std::string& file : {csv, json}) {
      CliRun r = run(std::string("--fps ") + fps + " " + file);
      EXPECT_NE(r.code, 0) << fps << " " << file;
      EXPECT_NE(r.err.find("motion_bad_fps"), std::string::npos) << fps << " " << r.err;
    }
  }
  EXPECT_EQ(run("--fps 30 " + json).code, 0);
  fs::create_directories(dir_ / "folder.json");
  ASSERT_EQ(::mkfifo((dir_ / "pipe.csv").c_str(), 0600), 0);
  for (const char* name : {"folder.json", "pipe.csv"}) {
    CliRun r = run((dir_ / name).string());
    EXPECT_NE(r.code, 0) << name;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
}

// hanctl segment: consecutive segments sharing their boundary frame, no frame lost, each file's hash the
// one printed; longer than the gateway's 600-s reading limit; never over an earlier cut.
class SegmentCli : public han::test::ScratchDirTest {
 protected:
  CliRun run(const std::string& args) { return han::test::run_cli(HANCTL, "segment " + args, dir_); }
};

TEST_F(SegmentCli, CutsALongEpisodeIntoSegmentsThatLoseNoFrame) {
  MotionLimits long_enough;
  long_enough.max_duration_s = 1000;
  const Motion m = validate_motion(testing::synthetic_motion(7300, 29, 10), long_enough).value();  // 729.9 s
  const fs::path csv = dir_ / "long.csv";
  std::ofstream(csv) << write_motion_csv(m);
  const CliRun r = run(csv.string() + " --fps 10 --seconds 300 --out " + (dir_ / "seg").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 2u);  // 300 s, then 429.9 s: the 129.9-s remainder joins the last segment
  std::size_t next = 0;
  for (const auto& row : rows) {
    const Motion seg = read_motion_file(row["file"].get<std::string>(), std::nullopt, 10.0, long_enough).value();
    EXPECT_EQ(row["episode_hash"], episode_hash(seg).hex());
    EXPECT_EQ(row["start_s"].get<double>(), static_cast<double>(next) / 10);
    EXPECT_EQ(seg.frames.front().root_pos, m.frames[next].root_pos);
    next += seg.frames.size() - 1;  // the next segment starts on this one's last frame
  }
  EXPECT_EQ(next, m.frames.size() - 1);
  EXPECT_EQ(rows[1]["file"].get<std::string>(), (dir_ / "seg" / "long_001.csv").string());
  const CliRun again = run(csv.string() + " --fps 10 --seconds 300 --out " + (dir_ / "seg").string());
  EXPECT_NE(again.code, 0);
  EXPECT_NE(again.err.find("exists"), std::string::npos) << again.err;
  // The text says each segment's frame rate (a CSV keeps none) and that 429.9 s is over a default gateway.
  const CliRun text = run(csv.string() + " --fps 10 --seconds 300 --out " + (dir_ / "text").string());
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("at 10 fps"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("longer than 300 s"), std::string::npos) << text.err;
}

// A name already taken, even by a dangling link, stops the cut before any segment is written: nothing is
// written through the link, nothing is mixed with an earlier cut.
TEST_F(SegmentCli, WritesNothingWhenANameIsTaken) {
  const fs::path csv = dir_ / "m.csv";
  std::ofstream(csv) << write_motion_csv(validate_motion(testing::synthetic_motion(100), {}).value());  // 3.3 s
  fs::create_directories(dir_ / "o");
  fs::create_symlink(dir_ / "elsewhere.csv", dir_ / "o" / "m_001.csv");
  const CliRun r = run(csv.string() + " --seconds 1 --out " + (dir_ / "o").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "m_000.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere.csv"));
}

TEST_F(SegmentCli, RefusesALengthOrAMotionItCannotUse) {
  const fs::path csv = dir_ / "m.csv";
  std::ofstream(csv) << write_motion_csv(validate_motion(testing::synthetic_motion(50), {}).value());
  for (const char* bad : {"0", "-5", "nan", "5000"}) {
    const CliRun r = run(csv.string() + " --seconds " + bad + " --out " + (dir_ / "o").string());
    EXPECT_NE(r.code, 0) << bad;
  }
  const CliRun missing = run((dir_ / "none.csv").string() + " --out " + (dir_ / "o").string());
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("motion_io_error"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "m_000.csv"));
}

}  // namespace
}  // namespace han::validator
