// The gate end to end on short motions, its config, bands and validatorId.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "han/validator/bands.h"
#include "han/validator/motion_io.h"
#include "han/validator/report.h"
#include "test_gate_util.h"

namespace han::validator {
namespace {

using testing::default_config;
using testing::default_gate;
using testing::feasible;
using testing::g1;

TEST(Bands, FollowSpecOrder) {
  BandConfig c;
  BandInput in;
  in.survived = true;
  in.tracked_s = 10;
  in.mpjpe_mm = 30;
  in.foot_skate_cm_s = 2;
  EXPECT_EQ(assign_band(in, c).band, Band::A);
  EXPECT_EQ(assign_band(in, c).name, "A");
  in.mpjpe_mm = 60;
  EXPECT_EQ(assign_band(in, c).band, Band::B);
  in.foot_skate_cm_s = 9;
  EXPECT_EQ(assign_band(in, c).band, Band::C);
  in.survived = false;
  in.tracked_s = 1.5;
  EXPECT_EQ(assign_band(in, c).band, Band::reduced);
  in.tracked_s = 2.5;
  EXPECT_EQ(assign_band(in, c).band, Band::low);
  in.tracked_s = 0.5;
  EXPECT_EQ(assign_band(in, c).band, Band::reject);
}

TEST(Bands, RejectRules) {
  BandConfig c;
  BandInput in;
  in.survived = true;
  in.tracked_s = 10;
  in.foot_skate_cm_s = c.reject_max_skate_cm_s + 1;  // skate spam
  EXPECT_EQ(assign_band(in, c).band, Band::reject);
  in.foot_skate_cm_s = 0;
  in.kinematic_violations = {Reason{"joint_limit", 3.2, 2.9, "left_knee_joint (frame 3)"}};
  const BandVerdict v = assign_band(in, c);
  EXPECT_EQ(v.band, Band::reject);
  ASSERT_FALSE(v.reasons.empty());
  EXPECT_EQ(v.reasons[0].code, "joint_limit");
  EXPECT_EQ(v.reasons[0].value, 3.2);
  in.kinematic_violations.clear();
  in.residual_g_mean = c.reject_max_residual_mean_g + 0.01;
  EXPECT_EQ(assign_band(in, c).band, Band::reject);
  in.residual_g_mean = 0;
  in.residual_g_window_peak = c.reject_max_residual_window_g + 0.01;
  EXPECT_EQ(assign_band(in, c).band, Band::reject);
  in.residual_g_window_peak = std::numeric_limits<double>::quiet_NaN();  // a NaN metric must never pass
  const BandVerdict nan = assign_band(in, c);
  EXPECT_EQ(nan.band, Band::reject);
  ASSERT_FALSE(nan.reasons.empty());
  EXPECT_EQ(nan.reasons[0].code, "residual_g_window_peak");
}

TEST(Bands, OptionalAssistLimitForAandB) {
  BandConfig c;
  c.ab_max_assist_g = 0.05;
  BandInput in;
  in.survived = true;
  in.tracked_s = 10;
  in.assist_g_mean = 0.1;
  EXPECT_EQ(assign_band(in, c).band, Band::C);
  in.assist_g_mean = 0.01;
  EXPECT_EQ(assign_band(in, c).band, Band::A);
}

TEST(GateConfig, DefaultFileParsesAndUnknownFieldsFail) {
  const GateConfig c = default_config();
  EXPECT_GT(c.tracker.kp_per_limit, 0);
  auto bad = gate_config_from_json(nlohmann::json{{"tracker", {{"kp_per_limt", 3}}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, "config_invalid");
  EXPECT_EQ(bad.error().field, "tracker.kp_per_limt");
  auto range = gate_config_from_json(nlohmann::json{{"fall", {{"max_height_dev_m", -1}}}});
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().field, "fall.max_height_dev_m");
  auto s1 = gate_config_from_json(nlohmann::json{{"stage1", {{"max_root_speed_m_s", 4.5}}}});
  ASSERT_TRUE(s1.ok());
  EXPECT_EQ(s1->stage1.max_root_speed_m_s, 4.5);
}

// One source of truth: the structs' defaults are the shipped config's values, so a caller that builds a
// GateConfig in code (tests, the library's users) gets the gate that config/gate.json describes.
TEST(GateConfig, StructDefaultsAgreeWithTheShippedFile) {
  EXPECT_EQ(to_json(GateConfig{}), to_json(default_config()))
      << nlohmann::json::diff(to_json(GateConfig{}), to_json(default_config())).dump(1);
}

TEST(ValidatorId, ChangesWithEveryPart) {
  const Gate& gate = default_gate();
  const ValidatorIdParts base = gate.validator_id();
  EXPECT_EQ(base.mujoco_version, mj_versionString());
  EXPECT_EQ(base.id, gate.validator_id().id);
  EXPECT_NE(base.id, gate.validator_id(0.0).id);  // the budget is a parameter
  GateConfig c = default_config();
  c.tracker.kp_per_limit += 1;
  EXPECT_NE(base.id, Gate::create(g1(), c).value().validator_id().id);
  c = default_config();
  c.bands.a_max_mpjpe_mm += 1;
  EXPECT_NE(base.id, Gate::create(g1(), c).value().validator_id().id);
  // Every stage-1 threshold is a gate parameter: it reaches the validatorId and round-trips through config.
  for (double Stage1Config::*field :
       {&Stage1Config::joint_limit_tolerance_rad, &Stage1Config::contact_flag_max_height_m,
        &Stage1Config::static_contact_margin_s, &Stage1Config::body_support_height_m,
        &Stage1Config::static_contact_height_on_m, &Stage1Config::static_contact_height_off_m,
        &Stage1Config::skate_median_half_s,
        &Stage1Config::smoothing_cutoff_hz, &Stage1Config::min_violation_s,
        &Stage1Config::max_root_jump_m, &Stage1Config::residual_window_s}) {
    c = default_config();
    c.stage1.*field += 0.01;
    EXPECT_NE(base.id, Gate::create(g1(), c).value().validator_id().id);
    auto back = stage1_config_from_json(to_json(c.stage1));
    ASSERT_TRUE(back.ok()) << back.error().field;
    EXPECT_EQ((*back).*field, c.stage1.*field);
  }
  const nlohmann::json params = to_json(default_config());
  Bytes other = g1().model_bytes;
  other.push_back(' ');
  EXPECT_NE(make_validator_id("unitree_g1", other, g1().profile_bytes, params).id,
            make_validator_id("unitree_g1", g1().model_bytes, g1().profile_bytes, params).id);
  // The robot profile is part of the identity, not only the MJCF.
  ASSERT_FALSE(g1().profile_bytes.empty());
  Robot edited = g1();
  edited.profile_bytes.push_back(' ');
  EXPECT_NE(base.id, Gate::create(edited, default_config()).value().validator_id().id);
  const nlohmann::json j = to_json(base);
  EXPECT_EQ(j.at("validatorId"), base.id.hex());
  EXPECT_EQ(j.at("profileKeccak"), base.profile_hash.hex());
  EXPECT_EQ(j.at("params").at("controller").at("name"), "residual_force_tracker");
  EXPECT_EQ(j.at("params").at("controller").at("params"), to_json(default_config().tracker));
}

// A plugged-in controller: the limp one (no torques, no assist) under its own name and parameters.
class LimpFactory final : public ControllerFactory {
 public:
  explicit LimpFactory(double tag) : tag_(tag) {}
  std::unique_ptr<TrackingController> make(const Robot& /*robot*/, double /*budget*/) const override {
    class Limp final : public TrackingController {
     public:
      explicit Limp(double tag) : tag_(tag) {}
      void reset(const mjModel* /*m*/, const TrackingReference& /*ref*/, mjData* /*scratch*/) override {}
      void compute(const mjModel* m, const mjData* /*d*/, int /*step*/, ControlOutput& out) override {
        out.torque.assign(static_cast<std::size_t>(m->nu), 0.0);
      }
      std::string name() const override { return "limp"; }
      nlohmann::json params() const override { return {{"tag", tag_}}; }

     private:
      double tag_;
    };
    return std::make_unique<Limp>(tag_);
  }

 private:
  double tag_;
};

TEST(Gate, TakesAControllerFactoryAndHashesIt) {
  auto limp = Gate::create(g1(), default_config(), std::make_shared<LimpFactory>(1.0));
  ASSERT_TRUE(limp.ok());
  const ValidatorIdParts id = limp->validator_id();
  EXPECT_NE(id.id, default_gate().validator_id().id);
  EXPECT_EQ(nlohmann::json::parse(id.params_json).at("controller").at("name"), "limp");
  EXPECT_NE(id.id, Gate::create(g1(), default_config(), std::make_shared<LimpFactory>(2.0)).value().validator_id().id);
  // What the gate builds the reference with is hashed whatever the controller (not only as its params).
  GateConfig stride = default_config();
  stride.tracker.reference_dynamics_stride = 1;
  EXPECT_NE(id.id, Gate::create(g1(), stride, std::make_shared<LimpFactory>(1.0)).value().validator_id().id);
  auto r = limp->run(feasible("stand", 3.0));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->survived);  // the gate ran the plugged controller, not the built-in tracker
  EXPECT_EQ(r->fall_reason, "fall_height");
  EXPECT_EQ(r->validator_id, id.id);
}

// A factory that throws on its `fail_at`-th make (1-based): Gate::create makes one for the validatorId,
// Gate::run one per run.
class ThrowingFactory final : public ControllerFactory {
 public:
  explicit ThrowingFactory(int fail_at) : fail_at_(fail_at) {}
  std::unique_ptr<TrackingController> make(const Robot& robot, double budget) const override {
    if (++made_ == fail_at_) throw std::runtime_error("factory broke");
    return LimpFactory(0).make(robot, budget);
  }

 private:
  int fail_at_;
  mutable int made_ = 0;
};

TEST(Gate, AThrowingControllerIsAnErrorNotAnException) {
  auto created = Gate::create(g1(), default_config(), std::make_shared<ThrowingFactory>(1));
  ASSERT_FALSE(created.ok());
  EXPECT_EQ(created.error().code, "controller_failed");
  auto gate = Gate::create(g1(), default_config(), std::make_shared<ThrowingFactory>(2));
  ASSERT_TRUE(gate.ok());
  Result<GateResult> r = make_error("unset", "", "");
  EXPECT_NO_THROW(r = gate->run(feasible("stand", 1.5)));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "simulation_failed");
  EXPECT_NE(r.error().detail.find("factory broke"), std::string::npos) << r.error().detail;
}

TEST(Gate, RefusesAnInvalidAssistBudget) {
  const Motion m = feasible("stand", 1.5);
  for (double b : {-0.1, std::nan(""), std::numeric_limits<double>::infinity(), 11.0}) {
    GateOptions o;
    o.assist_budget = b;
    auto r = default_gate().run(m, o);
    ASSERT_FALSE(r.ok()) << b;
    EXPECT_EQ(r.error().code, "assist_budget_invalid");
    EXPECT_EQ(r.error().field, "assist_budget");
  }
  GateConfig c = default_config();
  c.tracker.assist_budget = -1;
  EXPECT_EQ(Gate::create(g1(), c).error().field, "tracker.assist_budget");
}

TEST(Gate, StandingPassesWithBandA) {
  auto r = default_gate().run(feasible("stand", 3.0));
  ASSERT_TRUE(r.ok()) << r.error().detail;
  EXPECT_TRUE(r->survived);
  EXPECT_EQ(r->band, Band::A) << (r->reasons.empty() ? "" : r->reasons[0].text());
  EXPECT_LT(r->mpjpe_mm, 10);
  EXPECT_DOUBLE_EQ(r->tracked_s, r->duration_s);
  EXPECT_EQ(r->episode_hash, episode_hash(feasible("stand", 3.0)));
  EXPECT_EQ(r->validator_id, default_gate().validator_id().id);
  const nlohmann::json j = to_json(*r);
  for (const char* k : {"survived", "tracked_s", "mpjpe_mm", "foot_skate_cm_s", "residual_g_mean", "residual_g_peak",
                        "assist_g_mean", "assist_g_peak", "band", "band_name", "reasons", "episode_hash",
                        "validator_id", "sim_seconds", "wall_seconds"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
}

TEST(Gate, TeleportFailsInTheWorldFrame) {
  // Stage 1's root checks are switched off here so that stage 2 alone must catch it.
  GateConfig c = default_config();
  c.stage1.max_root_speed_m_s = 1e3;
  c.stage1.max_root_acc_m_s2 = 1e5;
  c.stage1.max_root_jump_m = 1e3;
  c.bands.reject_max_residual_mean_g = 100;
  c.bands.reject_max_residual_window_g = 100;
  const Gate gate = Gate::create(g1(), c).value();
  auto r = gate.run(make_teleport(feasible("stand", 4.0), 2.0, {0.6, 0.0, 0.0}));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->survived);
  EXPECT_EQ(r->fall_reason, "fall_drift");
  EXPECT_NEAR(r->tracked_s, 2.0, 0.1);
}

TEST(Gate, FloatingRootFailsEvenAtTheDefaultBudget) {
  GateConfig c = default_config();
  c.bands.reject_max_residual_window_g = 100;
  const Gate gate = Gate::create(g1(), c).value();
  auto r = gate.run(make_floating(feasible("stand", 5.0), 2.0, 1.0, 0.3));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->survived);
  EXPECT_EQ(r->fall_reason, "fall_height");
}

TEST(Gate, AHugeOffsetIsRejectedNotPassedAsNull) {
  // Finite input whose stage-1 numbers overflow: a NaN metric must reject, with a reason.
  Motion m = feasible("stand", 2.0);
  for (auto& f : m.frames) f.root_pos[0] += 1e300;
  auto r = default_gate().run(m);
  ASSERT_TRUE(r.ok()) << r.error().code;
  EXPECT_EQ(r->band, Band::reject);
  EXPECT_FALSE(r->reasons.empty());
}

TEST(Gate, RefusesAMotionForAnotherRobot) {
  Motion m = feasible("stand", 1.0);
  for (auto& f : m.frames) f.joints.pop_back();
  m.joint_count -= 1;
  auto r = default_gate().run(m);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "motion_joint_count");
}

TEST(Report, CsvHasOneRowPerFrameAndSvgPlots) {
  auto r = default_gate().run(feasible("stand", 1.0));
  ASSERT_TRUE(r.ok());
  const std::string csv = series_csv(*r, g1().profile.joints);
  const auto rows = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n'));
  EXPECT_EQ(rows, r->stage2.frames.size() + 1);
  EXPECT_NE(csv.find("tau_left_knee_joint"), std::string::npos);
  EXPECT_EQ(r->stage2.frames.size(), 31u);  // 1 s at 30 fps, both ends
  const std::string svg = series_svg(*r);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
}

}  // namespace
}  // namespace han::validator
