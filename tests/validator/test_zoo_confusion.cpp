// SPEC §5.3 / issue 4 "must show" 2: the zoo's confusion matrix at the default budget. Every feasible
// motion survives with band ≥ 3 (C); every fake fails, is rejected (band 0) or is refused as input.
#include <gtest/gtest.h>

#include <cstdio>

#include "han/validator/motion_io.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

TEST(ZooConfusion, DefaultBudgetSeparatesFeasibleFromFakes) {
  const Gate& gate = testing::default_gate();
  auto zoo = make_zoo(testing::g1());
  ASSERT_TRUE(zoo.ok()) << zoo.error().detail;
  int tp = 0, fn = 0, tn = 0, fp = 0;
  std::printf("%-28s %-5s %-4s %6s %7s %6s %6s %6s %4s  %s\n", "motion", "label", "surv", "d_s", "mu_mm", "phi",
              "resid", "assist", "band", "reasons");
  for (const ZooMotion& z : *zoo) {
    if (z.invalid_input) {
      // The encoded motion must be refused by the reader; the gate never sees it.
      auto read = parse_motion_csv(write_motion_csv(z.motion), z.motion.fps, MotionLimits{});
      EXPECT_FALSE(read.ok()) << z.name;
      std::printf("%-28s %-5s refused as input (%s)\n", z.name.c_str(), "fake", read.ok() ? "?" : read.error().code.c_str());
      (read.ok() ? fp : tn) += 1;
      continue;
    }
    auto r = gate.run(z.motion, GateOptions{.assist_budget = std::nullopt, .keep_series = false, .record_inputs = nullptr, .progress = {}});
    ASSERT_TRUE(r.ok()) << z.name << ": " << r.error().detail;
    std::string why;
    for (const auto& s : r->reasons) why += (why.empty() ? "" : "; ") + s.text();
    std::printf("%-28s %-5s %-4s %6.2f %7.1f %6.2f %6.3f %6.3f %4d  %s\n", z.name.c_str(),
                z.feasible ? "feas" : "fake", r->survived ? "yes" : "no", r->tracked_s, r->mpjpe_mm,
                r->foot_skate_cm_s, r->residual_g_mean, r->assist_g_mean, band_number(r->band), why.c_str());
    if (z.feasible) {
      const bool pass = r->survived && is_accepted(r->band);
      EXPECT_TRUE(pass) << z.name << " should pass: " << why;
      (pass ? tp : fn) += 1;
    } else {
      const bool caught = !r->survived || r->band == Band::reject;
      EXPECT_TRUE(caught) << z.name << " should be caught";
      (caught ? tn : fp) += 1;
    }
  }
  std::printf("confusion: feasible passed %d, feasible failed %d, fakes caught %d, fakes passed %d\n", tp, fn, tn, fp);
  EXPECT_EQ(fn, 0);
  EXPECT_EQ(fp, 0);
  EXPECT_GT(tp, 0);
  EXPECT_GT(tn, 0);
}

}  // namespace
}  // namespace han::validator
