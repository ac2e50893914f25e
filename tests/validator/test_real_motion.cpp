// Real retargeted captures (../shared/reference/motions/g1_moves, CC BY 4.0, see its README): short
// windows of a few clips pass the gate at the default budget with band ≥ 3 (C), and every fake made from
// them (hanctl fake's kinds) is caught. Stage 1 must read physics, not capture noise (issue 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "han/validator/eval.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

namespace fs = std::filesystem;

const fs::path kMoves = fs::path(HAN_REFERENCE_DIR) / "motions" / "g1_moves";

// Four clips (dances and moves), the first 4-s window of each. Not every clip's fakes are all caught, and
// the reason is documented in docs/validator.md: the opening seconds of quiet clips (B_HandsUp,
// B_StretchDance, J_Dance18_TikTok) stay within the motors even played ×3 faster, so that "fake" is
// physically executable (TikTok's was caught only by the old φ, which read toe-off frames as skate).
// B_Fence2 used to read φ above the skate spam rule (markerless foot skate); on the stance core it does not.
std::vector<EvalCase> cases() {
  EvalLoadOptions o;
  o.csv_fps = 60;  // g1_moves is 60 fps (its README)
  o.window_s = 4.0;
  o.max_windows = 1;
  o.fakes = true;
  std::vector<EvalCase> all;
  for (const char* clip : {"B_Fence2", "J_ShortDance16_JazzWalk", "M_Move11", "M_Move18"}) {
    const fs::path file = kMoves / (std::string(clip) + ".csv");
    if (!fs::exists(file)) {
      ADD_FAILURE() << "missing " << file << ": the real-motion reference set must be at ../shared/reference/motions/g1_moves";
      return {};
    }
    auto more = load_eval_file(file.string(), testing::g1(), o);
    all.insert(all.end(), more.begin(), more.end());
  }
  return all;
}

TEST(RealMotion, G1MovesWindowsPassAndTheirFakesAreCaught) {
  const auto cs = cases();
  ASSERT_FALSE(cs.empty());
  const auto rows = run_eval(testing::default_gate(), cs, EvalRunOptions{});
  std::printf("%s", format_eval_rows(rows).c_str());
  for (const EvalRow& r : rows) {
    std::string why;
    for (const Reason& x : r.reasons) why += x.text() + "; ";
    if (r.feasible) {
      EXPECT_TRUE(r.ran && r.survived) << r.name << ": " << why;
      EXPECT_GE(r.band, Band::C) << r.name << ": " << why;
    } else {
      EXPECT_FALSE(r.accepted()) << r.name << " should be caught";
    }
  }
  const EvalSummary s = summarize_eval(rows);
  std::printf("%s", format_eval_tables(s).c_str());
  EXPECT_EQ(s.real.cases, 4);
  EXPECT_EQ(s.fakes.cases, static_cast<int>(4 * fake_kind_names().size()));
}

// J_Dance12_LushLife's window at 20 s opens on a capture glitch: in its first three frames the root
// steps 4 cm and the right shoulder swings at 43 rad/s and back. Started at the glitch's velocity the robot
// fell (orientation) 0.112 s in; started at the velocity averaged over the reference smoothing window, as
// the gate does, it tracks the window (docs/validator.md, "The start velocity").
TEST(RealMotion, AWindowOpeningOnACaptureGlitchIsTracked) {
  EvalLoadOptions o;
  o.csv_fps = 60;
  o.window_s = 4.0;
  const fs::path file = kMoves / "J_Dance12_LushLife.csv";
  ASSERT_TRUE(fs::exists(file)) << file;
  const auto all = load_eval_file(file.string(), testing::g1(), o);
  const auto it = std::find_if(all.begin(), all.end(), [](const EvalCase& c) { return std::abs(c.start_s - 20.0) < 1e-9; });
  ASSERT_NE(it, all.end());
  const auto rows = run_eval(testing::default_gate(), {*it}, EvalRunOptions{});
  ASSERT_EQ(rows.size(), 1u);
  std::string why;
  for (const Reason& x : rows[0].reasons) why += x.text() + "; ";
  EXPECT_TRUE(rows[0].ran && rows[0].survived) << rows[0].name << ": " << why;
  EXPECT_GE(rows[0].band, Band::C) << why;
}

}  // namespace
}  // namespace han::validator
