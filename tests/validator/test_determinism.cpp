// SPEC §5.5 / issue 4 "must show" 3: the same motion on 2 threads and in 3 runs gives bit-identical
// metrics (doubles compared with ==, and the metrics JSON byte for byte).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "test_gate_util.h"

namespace han::validator {
namespace {

void expect_identical(const GateResult& a, const GateResult& b) {
  EXPECT_EQ(a.survived, b.survived);
  EXPECT_EQ(a.tracked_s, b.tracked_s);
  EXPECT_EQ(a.mpjpe_mm, b.mpjpe_mm);
  EXPECT_EQ(a.world_mpjpe_mm, b.world_mpjpe_mm);
  EXPECT_EQ(a.e_vel_mm, b.e_vel_mm);
  EXPECT_EQ(a.e_acc_mm, b.e_acc_mm);
  EXPECT_EQ(a.foot_skate_cm_s, b.foot_skate_cm_s);
  EXPECT_EQ(a.sim_foot_skate_cm_s, b.sim_foot_skate_cm_s);
  EXPECT_EQ(a.residual_g_mean, b.residual_g_mean);
  EXPECT_EQ(a.residual_g_peak, b.residual_g_peak);
  EXPECT_EQ(a.assist_g_mean, b.assist_g_mean);
  EXPECT_EQ(a.assist_g_peak, b.assist_g_peak);
  EXPECT_EQ(a.band, b.band);
  EXPECT_EQ(a.stage2.peak_torque_ratio, b.stage2.peak_torque_ratio);
  ASSERT_EQ(a.stage2.frames.size(), b.stage2.frames.size());
  for (std::size_t k = 0; k < a.stage2.frames.size(); ++k) {
    EXPECT_EQ(a.stage2.frames[k].mpjpe_mm, b.stage2.frames[k].mpjpe_mm);
    EXPECT_EQ(a.stage2.frames[k].root_height_m, b.stage2.frames[k].root_height_m);
  }
  EXPECT_EQ(metrics_json(a).dump(), metrics_json(b).dump());
}

TEST(Determinism, TwoThreadsThreeRunsBitIdentical) {
  const Gate& gate = testing::default_gate();
  const Motion walk = testing::feasible("walk_0.5", 3.0);
  std::vector<GateResult> results;
  for (int run = 0; run < 3; ++run) {
    std::vector<Result<GateResult>> out(2, Error{});
    std::vector<std::thread> workers;
    for (int t = 0; t < 2; ++t) workers.emplace_back([&, t] { out[static_cast<std::size_t>(t)] = gate.run(walk); });
    for (auto& w : workers) w.join();
    for (auto& r : out) {
      ASSERT_TRUE(r.ok()) << r.error().detail;
      results.push_back(std::move(*r));
    }
  }
  ASSERT_EQ(results.size(), 6u);
  EXPECT_GT(results[0].sim_seconds, 1.0);  // the simulation really ran
  for (std::size_t i = 1; i < results.size(); ++i) expect_identical(results[0], results[i]);
}

// A progress observer sees each simulated second and the end, and changes nothing in the result.
TEST(Determinism, ProgressObserverChangesNothing) {
  const Gate& gate = testing::default_gate();
  const Motion walk = testing::feasible("walk_0.5", 3.0);
  std::vector<std::pair<double, double>> seen;
  GateOptions observed;
  observed.progress = [&](double simulated_s, double duration_s) { seen.emplace_back(simulated_s, duration_s); };
  auto a = gate.run(walk);
  auto b = gate.run(walk, observed);
  ASSERT_TRUE(a.ok() && b.ok());
  expect_identical(*a, *b);
  ASSERT_EQ(seen.size(), 4u);  // 0, 1, 2 s, and the end
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(seen[static_cast<std::size_t>(k)].first, k, 1e-9);
  EXPECT_EQ(seen.back().first, b->sim_seconds);
  EXPECT_EQ(seen.back().second, b->duration_s);
}

TEST(Determinism, AssistOverrideChangesTheValidatorId) {
  const Gate& gate = testing::default_gate();
  const Motion stand = testing::feasible("stand", 1.0);
  auto a = gate.run(stand, GateOptions{.assist_budget = 0.0, .keep_series = false, .record_inputs = nullptr, .progress = {}});
  auto b = gate.run(stand, GateOptions{.assist_budget = 0.2, .keep_series = false, .record_inputs = nullptr, .progress = {}});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->validator_id, b->validator_id);
  EXPECT_EQ(a->assist_g_peak, 0.0);
}

}  // namespace
}  // namespace han::validator
