// hanctl eval's library (validator/eval.h) and the command: windows, labels, fakes (the NaN fake refused
// as input), rows independent of the job count, the confusion matrix, and the CLI's table, CSV and JSON.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cli_run.h"
#include "han/validator/eval.h"
#include "han/validator/motion_io.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;

Motion frames(int n, double fps) {
  Motion m;
  m.fps = fps;
  m.joint_count = 1;
  for (int i = 0; i < n; ++i) m.frames.push_back(MotionFrame{{static_cast<double>(i), 0, 0.8}, {1, 0, 0, 0}, {0.0}, {}});
  return m;
}

TEST(EvalWindows, ConsecutiveWindowsShareTheBoundaryFrameAndKeepAHalfRemainder) {
  const auto w = cut_windows(frames(36, 10), 1.0);  // 35 intervals: 10, 10, 10, then 5 (kept)
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0].first, 0.0);
  EXPECT_EQ(w[1].first, 1.0);
  EXPECT_EQ(w[3].first, 3.0);
  EXPECT_EQ(w[0].second.frames.size(), 11u);
  EXPECT_EQ(w[3].second.frames.size(), 6u);
  EXPECT_EQ(w[1].second.frames.front().root_pos[0], 10.0);
  EXPECT_EQ(w[0].second.frames.back().root_pos[0], 10.0);
  EXPECT_EQ(cut_windows(frames(34, 10), 1.0).size(), 3u);  // a remainder of 3 of 10 intervals is dropped
  EXPECT_EQ(cut_windows(frames(8, 10), 1.0).size(), 1u);   // shorter than a window: whole
  EXPECT_EQ(cut_windows(frames(8, 10), 0).front().second.frames.size(), 8u);
}

// Segments to submit lose no frame: a remainder under half a window joins the last segment.
TEST(EvalWindows, JoinedRemainderKeepsEveryFrame) {
  const auto w = cut_windows(frames(34, 10), 1.0, ShortRemainder::join);  // 33 intervals: 10, 10, 13
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[2].first, 2.0);
  EXPECT_EQ(w[2].second.frames.size(), 14u);
  EXPECT_EQ(w[2].second.frames.back().root_pos[0], 33.0);
  const auto half = cut_windows(frames(36, 10), 1.0, ShortRemainder::join);  // a half remainder stays apart
  ASSERT_EQ(half.size(), 4u);
  EXPECT_EQ(half[3].second.frames.size(), 6u);
  EXPECT_EQ(cut_windows(frames(8, 10), 1.0, ShortRemainder::join).size(), 1u);
}

TEST(EvalLabels, ParsesAndRefusesBadLines) {
  auto l = parse_eval_labels("name,label\nwalk,feasible\r\nfloat,infeasible\n\n");
  ASSERT_TRUE(l.ok());
  EXPECT_TRUE(l->at("walk"));
  EXPECT_FALSE(l->at("float"));
  auto bad = parse_eval_labels("walk,feasible\nfloat,fake\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, "eval_labels_invalid");
  EXPECT_EQ(bad.error().field, "labels:2");
}

class EvalFolder : public han::test::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    han::test::spit(dir_ / "stand.csv", write_motion_csv(testing::feasible("stand", 2.0)));
    han::test::spit(dir_ / "sway.json", write_motion_json(testing::feasible("weight_shift", 2.0)));
    han::test::spit(dir_ / "README.md", "not a motion\n");
  }
};

TEST_F(EvalFolder, LoadsEveryMotionWithWindowsFakesAndLabels) {
  EvalLoadOptions o;
  o.window_s = 1.0;
  o.fakes = true;
  o.labels = {{"sway", false}};
  auto cases = load_eval_cases(dir_.string(), testing::g1(), o);
  ASSERT_TRUE(cases.ok()) << cases.error().detail;
  const std::size_t per_window = 1 + fake_kind_names().size();
  ASSERT_EQ(cases->size(), 2 * 2 * per_window);  // two files, two 1-s windows each
  const EvalCase& first = cases->front();
  EXPECT_EQ(first.name, "stand@0s");
  EXPECT_EQ(first.kind, "real");
  EXPECT_TRUE(first.feasible);
  EXPECT_EQ((*cases)[per_window].name, "stand@1s");
  EXPECT_FALSE((*cases)[2 * per_window].feasible) << "sway is labelled infeasible";
  int refused = 0;
  for (const EvalCase& c : *cases) {
    if (c.kind != "real") {
      EXPECT_FALSE(c.feasible) << c.name;
    }
    if (c.kind == "nan") {
      EXPECT_TRUE(c.input_error.has_value()) << c.name;
    }
    refused += c.input_error ? 1 : 0;
  }
  EXPECT_EQ(refused, 4) << "only the NaN fakes are refused as input";

  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  auto none = load_eval_cases(empty.string(), testing::g1(), o);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, "eval_no_motions");
}

TEST_F(EvalFolder, RowsDoNotDependOnJobsAndTheConfusionMatrixCountsThem) {
  EvalLoadOptions o;
  o.fakes = true;
  auto cases = load_eval_cases(dir_.string(), testing::g1(), o);
  ASSERT_TRUE(cases.ok());
  std::size_t calls = 0;
  EvalRunOptions one{.assist_budget = std::nullopt, .jobs = 1, .progress = [&](std::size_t, std::size_t) { ++calls; }};
  const auto a = run_eval(testing::default_gate(), *cases, one);
  EXPECT_EQ(calls, cases->size());
  const auto b = run_eval(testing::default_gate(), *cases, EvalRunOptions{.assist_budget = std::nullopt, .jobs = 2, .progress = {}});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].band, b[i].band) << a[i].name;
    EXPECT_EQ(a[i].mpjpe_mm, b[i].mpjpe_mm) << a[i].name;  // bit-identical whatever the thread
    EXPECT_EQ(a[i].assist_g_mean, b[i].assist_g_mean) << a[i].name;
  }
  const EvalSummary s = summarize_eval(a);
  EXPECT_EQ(s.real.cases, 2);
  EXPECT_EQ(s.feasible_accepted + s.feasible_rejected, 2);
  EXPECT_EQ(s.infeasible_accepted + s.infeasible_rejected, static_cast<int>(2 * fake_kind_names().size()));
  EXPECT_EQ(s.feasible_accepted, 2) << format_eval_rows(a);
  EXPECT_EQ(s.by_kind.at("nan").reasons.at("input_refused"), 2);
  EXPECT_EQ(s.by_kind.at("floating").cases, 2);
  EXPECT_EQ(s.by_kind.at("floating").accepted, 0) << format_eval_rows(a);
  EXPECT_NE(format_eval_tables(s).find("confusion"), std::string::npos);
}

TEST_F(EvalFolder, StageOneAloneGivesItsRejectReasonsAndTheBandLimits) {
  EvalLoadOptions o;
  o.fakes = true;
  auto cases = load_eval_cases(dir_.string(), testing::g1(), o);
  ASSERT_TRUE(cases.ok());
  const auto rows = run_eval_stage1(testing::default_gate(), *cases);
  ASSERT_EQ(rows.size(), cases->size());
  const auto code_in = [](const EvalRow& r, const std::string& code) {
    for (const Reason& why : r.reasons)
      if (why.code == code) return true;
    return false;
  };
  for (const EvalRow& r : rows) {
    if (r.kind == "real") {
      EXPECT_TRUE(r.reasons.empty()) << r.name;
      EXPECT_GT(r.duration_s, 1.9) << r.name;
    }
    if (r.kind == "sliding") {
      EXPECT_TRUE(code_in(r, "foot_skate_cm_s")) << r.name << " φ " << r.foot_skate_cm_s;
    }
    if (r.kind == "knee_hyperextension") {
      EXPECT_TRUE(code_in(r, "joint_limit")) << r.name;
    }
    if (r.kind == "nan") {
      EXPECT_FALSE(r.ran) << r.name;
    }
  }
  const BandConfig& bands = testing::default_gate().config().bands;
  const std::string table = format_check_distributions(rows, bands);
  char want[64];
  std::snprintf(want, sizeof want, "residual_g_mean %.4g ", bands.reject_max_residual_mean_g);
  EXPECT_NE(table.find(want), std::string::npos) << table;
  std::snprintf(want, sizeof want, "foot_skate_cm_s %.4g ", bands.reject_max_skate_cm_s);
  EXPECT_NE(table.find(want), std::string::npos) << table;
  std::snprintf(want, sizeof want, "torque_window %.4g ", testing::default_gate().config().stage1.max_window_torque_ratio);
  EXPECT_NE(table.find(want), std::string::npos) << table;
}

class EvalCli : public EvalFolder {
 protected:
  han::test::CliRun run(const std::string& args) { return han::test::run_cli(HANCTL, "eval " + args, dir_); }
};

TEST_F(EvalCli, PrintsTablesWritesCsvAndJson) {
  const fs::path csv = dir_ / "out" / "rows.csv";
  fs::create_directories(csv.parent_path());
  const auto r = run(dir_.string() + " --jobs 2 --csv " + csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stand"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ALL feasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("confusion"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("2/2 cases"), std::string::npos) << r.err;  // the progress bar
  const std::string rows = han::test::slurp(csv);
  EXPECT_EQ(rows.rfind("name,clip,kind,label", 0), 0u);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3);

  const auto j = run(dir_.string() + " --json --assist 0");
  ASSERT_EQ(j.code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  ASSERT_EQ(doc.at("rows").size(), 2u);
  EXPECT_EQ(doc.at("rows")[0].at("assist_g_peak").get<double>(), 0.0);
  EXPECT_EQ(doc.at("summary").at("feasible").at("cases").get<int>(), 2);
}

TEST_F(EvalCli, BadInputExitsNonZeroWithAMessage) {
  const auto missing = run((dir_ / "nope").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("eval_io_error"), std::string::npos) << missing.err;
  han::test::spit(dir_ / "labels.csv", "stand,maybe\n");
  const auto labels = run(dir_.string() + " --labels " + (dir_ / "labels.csv").string());
  EXPECT_EQ(labels.code, 1);
  EXPECT_NE(labels.err.find("eval_labels_invalid"), std::string::npos) << labels.err;
  EXPECT_EQ(run(dir_.string() + " --assist -1").code, 2);
  EXPECT_EQ(run(dir_.string() + " --fps 5").code, 2);
}

}  // namespace
}  // namespace han::validator
