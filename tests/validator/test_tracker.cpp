// The built-in tracker and stage 2 on hand-made references, and the controller interface.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "han/validator/gate.h"
#include "mujoco_env.h"
#include "stage2_run.h"
#include "tracking_reference.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

using testing::default_config;
using testing::feasible;
using testing::g1;

// A stand-in controller: no torques at all (a limp robot must fall).
class LimpController final : public TrackingController {
 public:
  void reset(const mjModel* /*m*/, const TrackingReference& /*ref*/, mjData* /*scratch*/) override {}
  void compute(const mjModel* m, const mjData* /*d*/, int /*step*/, ControlOutput& out) override {
    out.torque.assign(static_cast<std::size_t>(m->nu), 0.0);
  }
  std::string name() const override { return "limp"; }
  nlohmann::json params() const override { return nlohmann::json::object(); }
};

// The gate's tracking reference for a motion, built as the gate builds it.
struct Prepared {
  ModelPtr model;
  TrackingReference ref;
};

Prepared prepare(const Motion& motion) {
  Prepared p;
  p.model = testing::default_gate().robot().model;  // raw torque motors at the control rate
  const Stage1Config s1c;
  const Stage1Result s1 = run_stage1(g1(), motion, s1c).value();
  p.ref = build_tracking_reference(g1(), p.model.get(), motion, s1, s1c).value();
  return p;
}

TEST(Tracker, HoldsStandingUnderPurePhysics) {
  const Prepared p = prepare(feasible("stand", 4.0));
  TrackerConfig c = default_config().tracker;
  c.assist_budget = 0;
  auto ctl = make_residual_force_tracker(g1(), c);
  auto r = run_stage2(g1(), p.model.get(), p.ref, *ctl, FallCriterion{}, 30);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->survived) << r->fall_reason;
  EXPECT_LT(r->mpjpe_mm, 5);
  EXPECT_EQ(r->assist_g_peak, 0.0);
  for (double ratio : r->peak_torque_ratio) EXPECT_LE(ratio, 1.05);
  EXPECT_EQ(r->torque_excess_steps_over_5pct, 0.0);
}

TEST(Tracker, LimpRobotFallsByHeight) {
  const Prepared p = prepare(feasible("stand", 4.0));
  LimpController limp;
  auto r = run_stage2(g1(), p.model.get(), p.ref, limp, FallCriterion{}, 30);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->survived);
  EXPECT_EQ(r->fall_reason, "fall_height");
  EXPECT_LT(r->tracked_s, 2.0);
  EXPECT_GT(r->tracked_s, 0.1);
}

TEST(Tracker, AssistIsBoundedByTheBudget) {
  // A reference that rises 0.4 m off the floor: the assist saturates at B·m·g and the robot falls behind.
  Motion m = make_floating(feasible("stand", 4.0), 1.0, 2.0, 0.4);
  const Prepared p = prepare(m);
  for (double budget : {0.1, 0.3}) {
    TrackerConfig c = default_config().tracker;
    c.assist_budget = budget;
    auto ctl = make_residual_force_tracker(g1(), c);
    auto r = run_stage2(g1(), p.model.get(), p.ref, *ctl, FallCriterion{}, 30);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->survived);
    EXPECT_LE(r->assist_g_peak, budget + 1e-9);
    EXPECT_GT(r->assist_g_peak, 0.9 * budget);
  }
}

TEST(Tracker, UnstableSimulationIsAFailureNotACrash) {
  Prepared p = prepare(feasible("stand", 2.0));
  // A NaN in the reference's velocities poisons the initial state: MuJoCo warns and resets.
  p.ref.qvel[7] = std::nan("");
  TrackerConfig c = default_config().tracker;
  auto ctl = make_residual_force_tracker(g1(), c);
  auto r = run_stage2(g1(), p.model.get(), p.ref, *ctl, FallCriterion{}, 30);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->survived);
  EXPECT_EQ(r->fall_reason.rfind("unstable_", 0), 0u) << r->fall_reason;
}

// bench_validator's fair baseline: the inputs a gate run applied, replayed with plain mj_step on a fresh
// mjData, give the run's trajectory bit for bit (so the bare loop does the same contact work).
TEST(Stage2Inputs, ReplayWithMjStepReproducesTheRun) {
  const Gate& gate = testing::default_gate();
  Stage2Inputs in;
  GateOptions o;
  o.keep_series = false;
  o.record_inputs = &in;
  auto r = gate.run(feasible("walk_0.5", 1.5), o);
  ASSERT_TRUE(r.ok()) << r.error().detail;
  ASSERT_GT(in.steps(), 500);
  EXPECT_EQ(in.steps(), std::lround(r->sim_seconds / gate.robot().model->opt.timestep));
  const std::unique_ptr<mjModel, ModelDeleter> copy(mj_copyModel(nullptr, gate.robot().model.get()));
  mjModel* m = copy.get();
  DataPtr d = make_data(m);
  ASSERT_TRUE(replay_stage2_inputs(m, d.get(), in).ok());
  EXPECT_EQ(std::vector<double>(d->qpos, d->qpos + m->nq), in.qpos_end);
  EXPECT_EQ(std::vector<double>(d->qvel, d->qvel + m->nv), in.qvel_end);
  Stage2Inputs wrong = in;
  wrong.xfrc_root.pop_back();
  EXPECT_EQ(replay_stage2_inputs(m, d.get(), wrong).error().code, "replay_mismatch");
}

// The reference's inverse dynamics and grounding at every 5th sample, the last and both sides of each
// contact change, linear in between (TrackerConfig::reference_dynamics_stride): the strided grounding moves
// the root's height by far less than a millimetre from the every-sample one, so at the knots the strided
// dynamics is the every-sample one to rounding (the dynamics does not change with a vertical shift of
// the whole body and its contacts); between them it lies on the line joining its knots.
TEST(TrackingReference, SolvesTheDynamicsAtKnotsAndIsLinearBetween) {
  Motion walk = feasible("walk_0.5", 2.0);
  for (auto& f : walk.frames) f.root_pos[2] += 0.008;  // hovering 8 mm, as real captures do: grounded back down
  const ModelPtr model = testing::default_gate().robot().model;
  const Stage1Config s1c;
  const Stage1Result s1 = run_stage1(g1(), walk, s1c).value();
  const TrackingReference all = build_tracking_reference(g1(), model.get(), walk, s1, s1c, 0.1, 1).value();
  const TrackingReference knot = build_tracking_reference(g1(), model.get(), walk, s1, s1c, 0.1, 5).value();
  ASSERT_EQ(all.samples(), knot.samples());
  EXPECT_EQ(all.contacts, knot.contacts);
  const int n = all.samples();
  double max_dz = 0;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < all.nq; ++j) {
      const std::size_t i = static_cast<std::size_t>(k * all.nq + j);
      if (j != 2) EXPECT_EQ(all.qpos[i], knot.qpos[i]) << k << " " << j;
      else max_dz = std::max(max_dz, std::abs(all.qpos[i] - knot.qpos[i]));
    }
  }
  EXPECT_LT(max_dz, 1e-4);  // 0.012 mm here; without the line between knots, 6.4 mm
  const auto row = [](const std::vector<double>& v, int cols, int k) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(k) * cols, v.begin() + static_cast<std::ptrdiff_t>(k + 1) * cols);
  };
  const std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>> arrays = {
      {&all.feedforward, &knot.feedforward}, {&all.residual, &knot.residual}, {&all.com, &knot.com},
      {&all.com_vel, &knot.com_vel}, {&all.ang_vel, &knot.ang_vel}};
  std::vector<int> knots;
  int changes = 0;
  for (int k = 0; k < n; ++k) {
    const auto at = [&](int i) { return all.contacts[static_cast<std::size_t>(i)]; };
    const bool change = (k > 0 && at(k - 1) != at(k)) || (k + 1 < n && at(k + 1) != at(k));
    changes += change ? 1 : 0;
    if (k % 5 == 0 || k == n - 1 || change) knots.push_back(k);
  }
  ASSERT_GT(changes, 0);  // the walk's steps change the contacts
  int differ = 0;
  for (const auto& solved_and_strided : arrays) {
    // Not a structured binding: clang 14 (the ASan stage) cannot capture one in the lambda below.
    const std::vector<double>* a = solved_and_strided.first;
    const std::vector<double>* b = solved_and_strided.second;
    const int cols = static_cast<int>(a->size()) / n;
    for (int k : knots) {
      const std::vector<double> solved = row(*a, cols, k), strided = row(*b, cols, k);
      for (int c = 0; c < cols; ++c) {
        EXPECT_NEAR(strided[static_cast<std::size_t>(c)], solved[static_cast<std::size_t>(c)],
                    max_dz + 1e-6 * (1 + std::abs(solved[static_cast<std::size_t>(c)])))
            << "sample " << k << " column " << c;
      }
    }
    for (std::size_t i = 1; i < knots.size(); ++i) {
      const int lo = knots[i - 1], hi = knots[i];
      for (int k = lo + 1; k < hi; ++k) {
        const double w = static_cast<double>(k - lo) / (hi - lo);
        for (int c = 0; c < cols; ++c) {
          const auto at = [&](int r) { return (*b)[static_cast<std::size_t>(r * cols + c)]; };
          EXPECT_NEAR(at(k), (1 - w) * at(lo) + w * at(hi), 1e-9 * (1 + std::abs(at(k))));
          differ += (*a)[static_cast<std::size_t>(k * cols + c)] != at(k) ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(differ, 0);  // the samples between knots were not solved
}

// A gate run lends one mjData to stage 1 and the reference (run_stage1 / build_tracking_reference's
// scratch): whatever an earlier run left in it, the results are those of a fresh one, bit for bit.
TEST(TrackingReference, ScratchLeftByAnotherRunChangesNothing) {
  const Motion walk = feasible("walk_0.5", 2.0);
  const Motion sway = feasible("weight_shift", 1.0);
  const ModelPtr model = testing::default_gate().robot().model;
  const Stage1Config s1c;
  const Stage1Result fresh_s1 = run_stage1(g1(), walk, s1c).value();
  const TrackingReference fresh = build_tracking_reference(g1(), model.get(), walk, fresh_s1, s1c, 0.1, 5).value();

  const DataPtr scratch = make_data(model.get());
  const Stage1Result other = run_stage1(g1(), sway, s1c, scratch.get()).value();
  ASSERT_TRUE(build_tracking_reference(g1(), model.get(), sway, other, s1c, 0.1, 5, scratch.get()).ok());
  const Stage1Result lent_s1 = run_stage1(g1(), walk, s1c, scratch.get()).value();
  const TrackingReference lent = build_tracking_reference(g1(), model.get(), walk, lent_s1, s1c, 0.1, 5, scratch.get()).value();

  EXPECT_EQ(lent_s1.series.residual_g, fresh_s1.series.residual_g);
  EXPECT_EQ(lent_s1.series.joint_torque, fresh_s1.series.joint_torque);
  EXPECT_EQ(lent_s1.series.contacts, fresh_s1.series.contacts);
  EXPECT_EQ(lent.qpos, fresh.qpos);
  EXPECT_EQ(lent.feedforward, fresh.feedforward);
  EXPECT_EQ(lent.residual, fresh.residual);
  EXPECT_EQ(lent.com_vel, fresh.com_vel);
  EXPECT_EQ(lent.ang_vel, fresh.ang_vel);
}

TEST(TrackerConfig, RoundTripsThroughJson) {
  TrackerConfig c;
  c.kp_per_limit = 3.5;
  c.assist_budget = 0.25;
  c.reference_dynamics_stride = 3;
  auto back = tracker_config_from_json(to_json(c));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(to_json(*back), to_json(c));
  for (double stride : {0.0, 2.5, 101.0}) {
    auto bad = tracker_config_from_json(nlohmann::json{{"reference_dynamics_stride", stride}});
    ASSERT_FALSE(bad.ok()) << stride;
    EXPECT_EQ(bad.error().field, "tracker.reference_dynamics_stride");
  }
  auto ctl = make_residual_force_tracker(g1(), c);
  EXPECT_EQ(ctl->name(), "residual_force_tracker");
  EXPECT_EQ(ctl->params(), to_json(c));
}

}  // namespace
}  // namespace han::validator
