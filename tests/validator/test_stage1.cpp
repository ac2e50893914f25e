// Stage 1 (SPEC §5.1) on motions built from the robot's nominal pose: feasible ones pass with ≈0 residual
// and skate, each fake shows the reason it is fake.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_dynamics.h"
#include "mujoco_env.h"
#include "han/validator/gate.h"
#include "han/validator/motion_io.h"
#include "stage1_result.h"
#include "han/validator/zoo.h"
#include "test_motion_util.h"

namespace han::validator {
namespace {

class Stage1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new Robot(testing::project_g1()); }
  static void TearDownTestSuite() { delete robot_; }
  static const Robot& robot() { return *robot_; }
  static Robot* robot_;

  // Standing in the nominal pose for `seconds`; `edit(frame, t)` may change each frame.
  template <typename Edit>
  static Motion standing(double seconds, Edit edit, double fps = 30) {
    const NominalPose& p = robot().profile.nominal_pose;
    Motion m;
    m.fps = fps;
    m.joint_count = static_cast<int>(p.joints.size());
    const int n = static_cast<int>(std::lround(seconds * fps)) + 1;
    for (int i = 0; i < n; ++i) {
      MotionFrame f{p.root_pos, p.root_quat_wxyz, p.joints, std::nullopt};
      edit(f, i / fps);
      m.frames.push_back(f);
    }
    auto v = validate_motion(m, {});
    EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().code + " " + v.error().field);
    return std::move(v).value();
  }
  static Motion standing(double seconds) { return standing(seconds, [](MotionFrame&, double) {}); }

  static Stage1Result run(const Motion& m, const Stage1Config& c = {}) {
    auto r = run_stage1(robot(), m, c);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().code + " " + r.error().detail);
    return std::move(r).value();
  }
  static bool has(const Stage1Result& r, const std::string& code, int frame = -1) {
    for (const auto& v : r.violations)
      if (v.code == code && (frame < 0 || v.frame == frame)) return true;
    return false;
  }
  static double windowed_torque(const Stage1Result& r) {
    for (const Reason& c : r.checks)
      if (c.code == "torque_window") return c.value;
    return -1.0;
  }
  static std::string all(const Stage1Result& r) {
    std::string s;
    for (const auto& x : r.reasons) s += x + "\n";
    return s;
  }
};
Robot* Stage1::robot_ = nullptr;

// A deep squat (hips, knees, ankles) at `rate` Hz, as an edit for Stage1::standing.
auto squat(double rate) {
  return [rate](MotionFrame& f, double t) {
    const double s = 0.5 - 0.5 * std::cos(2 * M_PI * rate * t);
    f.joints[0] -= 0.6 * s, f.joints[6] -= 0.6 * s;
    f.joints[3] += 1.2 * s, f.joints[9] += 1.2 * s;
    f.joints[4] -= 0.6 * s, f.joints[10] -= 0.6 * s;
    f.root_pos[2] -= 0.2 * s;
  };
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

TEST_F(Stage1, StandingStillIsConsistent) {
  const Stage1Result r = run(standing(3.0));
  EXPECT_TRUE(r.kinematic_ok) << all(r);
  EXPECT_LT(r.residual_g_peak, 0.01);
  EXPECT_LT(r.residual_torque_nm_peak, 0.5);
  EXPECT_LT(r.foot_skate_cm_s, 0.01);
  EXPECT_DOUBLE_EQ(r.contact_fraction, 1.0);
  EXPECT_DOUBLE_EQ(r.body_support_fraction, 0.0);
  EXPECT_FALSE(r.contacts_from_flags);
  ASSERT_EQ(r.series.residual_g.size(), 91u);
  ASSERT_EQ(r.peak_torque_ratio.size(), 29u);
  EXPECT_GT(r.peak_torque_ratio_max, 0.0);  // knees and ankles hold the pose
  EXPECT_LT(r.peak_torque_ratio_max, 1.0);
  ASSERT_EQ(r.series.torque_ratio.size(), 91u);
  EXPECT_NEAR(r.torque_ratio_window_peak, r.peak_torque_ratio_max, 1e-6);  // constant pose
}

TEST_F(Stage1, FloatingRootNeedsTheWholeGravityWrench) {
  // Root +0.3 m from 1 s to 2 s (0.25 s smooth ramps): feet off the floor while "standing".
  const Motion m = standing(3.0, [](MotionFrame& f, double t) {
    f.root_pos[2] += 0.3 * smoothstep((t - 0.75) / 0.25) * (1 - smoothstep((t - 2.0) / 0.25));
  });
  const Stage1Result r = run(m);
  for (std::size_t k = 0; k < r.series.time_s.size(); ++k) {
    const double t = r.series.time_s[k];
    if (t > 1.1 && t < 1.9) {
      EXPECT_NEAR(r.series.residual_g[k], 1.0, 0.02) << "t=" << t;
      EXPECT_EQ(r.series.contacts[k], (std::array<std::uint8_t, 4>{0, 0, 0, 0}));
    }
    // Held still in the air, the residual is the model's weight exactly: its unit is mass_of·g, the same
    // m·g the tracker's assist is measured in.
    if (t > 1.25 && t < 1.75) {
      EXPECT_NEAR(r.series.residual_g[k], 1.0, 1e-9) << "t=" << t;
    }
    if (t < 0.7 || t > 2.3) {
      EXPECT_LT(r.series.residual_g[k], 0.01) << "t=" << t;
    }
  }
  EXPECT_GT(r.residual_g_mean, 0.25);
  EXPECT_GT(r.residual_g_peak, 1.0);
}

TEST_F(Stage1, FlagsClaimingContactInTheAirDoNotHoldTheRobotUp) {
  // The floating fake keeps the reference's flags (all feet "in contact") while the feet are 0.3 m up.
  const Motion m = standing(3.0, [](MotionFrame& f, double t) {
    f.root_pos[2] += 0.3 * smoothstep((t - 0.75) / 0.25) * (1 - smoothstep((t - 2.0) / 0.25));
    f.contacts = std::array<std::uint8_t, 4>{1, 1, 1, 1};
  });
  const Stage1Result r = run(m);
  EXPECT_TRUE(r.contacts_from_flags);
  for (std::size_t k = 0; k < r.series.time_s.size(); ++k)
    if (r.series.time_s[k] > 1.1 && r.series.time_s[k] < 1.9) {
      EXPECT_NEAR(r.series.residual_g[k], 1.0, 0.02);
    }
  EXPECT_GT(r.residual_g_window_peak, 0.95);  // a sustained second of hovering
  EXPECT_LT(r.residual_g_window_peak, r.residual_g_peak);
}

TEST_F(Stage1, BallisticFlightNeedsNoWrench) {
  // The rigid pose thrown upwards, feet well above the floor: free fall needs no force.
  const Motion m = standing(0.4, [](MotionFrame& f, double t) { f.root_pos[2] = 1.5 + 2.0 * t - 0.5 * 9.81 * t * t; }, 100);
  const Stage1Result r = run(m);
  EXPECT_DOUBLE_EQ(r.contact_fraction, 0.0);
  EXPECT_LT(r.residual_g_peak, 0.01);
}

TEST_F(Stage1, ContactFlagsOverrideInference) {
  Motion on = standing(1.0, [](MotionFrame& f, double) { f.contacts = std::array<std::uint8_t, 4>{1, 1, 1, 1}; });
  Motion off = standing(1.0, [](MotionFrame& f, double) { f.contacts = std::array<std::uint8_t, 4>{0, 0, 0, 0}; });
  const Stage1Result a = run(on), b = run(off);
  EXPECT_TRUE(a.contacts_from_flags);
  EXPECT_LT(a.residual_g_peak, 0.01);
  EXPECT_NEAR(b.residual_g_mean, 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(b.foot_skate_cm_s, 0.0);
}

TEST_F(Stage1, TeleportIsARootDiscontinuity) {
  // 0.5 m in one frame: the smoothing fit cannot follow the step, the raw frames stand far from it.
  // With the shipped thresholds (config/gate.json), which were set from real captures and fakes.
  const Stage1Config shipped = load_gate_config(HAN_SOURCE_DIR "/config/gate.json").value().stage1;
  for (double fps : {30.0, 60.0}) {
    const Motion m = standing(2.0, [](MotionFrame& f, double t) { if (t >= 1.0 - 1e-9) f.root_pos[0] += 0.5; }, fps);
    const Stage1Result r = run(m, shipped);
    EXPECT_FALSE(r.kinematic_ok);
    ASSERT_TRUE(has(r, "root_jump")) << all(r);
    for (const auto& v : r.violations)
      if (v.code == "root_jump") {
        EXPECT_NEAR(v.frame, fps, 0.1 * fps) << all(r);
      }
  }
  // Capture jitter of a few mm is not a jump.
  const Motion jitter = standing(2.0, [](MotionFrame& f, double t) { f.root_pos[0] += std::lround(t * 30) % 2 ? 0.01 : -0.01; });
  EXPECT_FALSE(has(run(jitter, shipped), "root_jump")) << all(run(jitter, shipped));
}

TEST_F(Stage1, APeakMustPersistToBreakARule) {
  // One frame of a joint 0.2 rad off (a retargeting glitch) is 36 rad/s by raw differences at 30 fps;
  // the fit and the persistence rule read it as noise. Held 0.3 s beyond the range, it is a violation.
  const Motion glitch = standing(2.0, [](MotionFrame& f, double t) { if (std::abs(t - 1.0) < 1e-6) f.joints[0] += 0.2; });
  const Stage1Result g = run(glitch);
  EXPECT_TRUE(g.kinematic_ok) << all(g);
  ASSERT_FALSE(g.checks.empty());
  bool recorded = false;
  for (const Reason& c : g.checks)
    if (c.code == "joint_speed") recorded = c.value > 0 && c.value < c.limit && c.limit == 30.0;
  EXPECT_TRUE(recorded) << "every check reports its worst value and limit, violated or not";
}

TEST_F(Stage1, JointLimitViolationNamesJointAndFrame) {
  const Motion m = standing(2.0, [](MotionFrame& f, double t) { if (t > 0.49 && t < 0.8) f.joints[3] = -0.3; });
  const Stage1Result r = run(m);
  EXPECT_TRUE(has(r, "joint_limit", 15)) << all(r);
  bool named = false;
  for (const auto& v : r.violations)
    if (v.code == "joint_limit") named = v.detail.find("left_knee_joint") != std::string::npos && v.count == 9;
  EXPECT_TRUE(named) << all(r);
  EXPECT_FALSE(has(r, "joint_speed")) << all(r);  // 0.6 rad in one frame is 18 rad/s: a limit, not a speed issue
}

TEST_F(Stage1, SmallLimitExcessWithinToleranceIsAccepted) {
  const Motion m = standing(1.0, [](MotionFrame& f, double) { f.joints[5] = 0.2618 + 0.01; });  // ankle roll
  EXPECT_FALSE(has(run(m), "joint_limit"));
}

TEST_F(Stage1, UpsideDownRoot) {
  // The rule is off by default (180°: a real LAFAN1 roll holds 171°); set, it fires.
  Stage1Config c;
  c.max_root_tilt_deg = 120;
  const Motion m = standing(1.0, [](MotionFrame& f, double) { f.root_quat_wxyz = {0, 1, 0, 0}; f.root_pos[2] = 1.0; });
  const Stage1Result r = run(m, c);
  EXPECT_TRUE(has(r, "upside_down", 0)) << all(r);
  // Lying on the back (90°) is not upside down.
  const Motion lying = standing(1.0, [](MotionFrame& f, double) {
    f.root_quat_wxyz = {std::sqrt(0.5), 0, std::sqrt(0.5), 0};
    f.root_pos[2] = 0.9;
  });
  EXPECT_FALSE(has(run(lying, c), "upside_down"));
}

TEST_F(Stage1, GroundPenetration) {
  const Motion m = standing(1.0, [](MotionFrame& f, double) { f.root_pos[2] -= 0.15; });
  const Stage1Result r = run(m);
  EXPECT_TRUE(has(r, "floor_penetration", 0)) << all(r);
  // Retargeted feet dip a few cm: tolerated.
  const Motion dip = standing(1.0, [](MotionFrame& f, double) { f.root_pos[2] -= 0.03; });
  EXPECT_TRUE(run(dip).kinematic_ok) << all(run(dip));
}

TEST_F(Stage1, NanFrameIsRefusedByTheReader) {
  Motion m = standing(1.0);
  m.frames[10].root_pos[2] = NAN;
  auto csv = parse_motion_csv(write_motion_csv(m), 30, {});
  ASSERT_FALSE(csv.ok());
  EXPECT_EQ(csv.error().code, "motion_non_finite");
  EXPECT_EQ(csv.error().field, "row 11, column 3");
}

TEST_F(Stage1, LyingOnTheFloorIsSupportedByTheBody) {
  // On its back (body x up), lowered until the lowest collision geom touches the floor.
  const double h = std::sqrt(0.5);
  Motion m = standing(1.0, [&](MotionFrame& f, double) { f.root_quat_wxyz = {h, 0, -h, 0}; f.root_pos[2] = 1.0; });
  {
    const Robot& rb = robot();
    DataPtr d = make_data(rb.model.get());
    const QposLayout l = qpos_layout(rb).value();
    std::vector<double> q = l.qpos0;
    const MotionFrame& f = m.frames[0];
    std::copy(f.root_pos.begin(), f.root_pos.end(), q.begin() + l.root_qpos_adr);
    std::copy(f.root_quat_wxyz.begin(), f.root_quat_wxyz.end(), q.begin() + l.root_qpos_adr + 3);
    for (std::size_t j = 0; j < f.joints.size(); ++j) q[static_cast<std::size_t>(l.joint_qpos_adr[j])] = f.joints[j];
    std::copy(q.begin(), q.end(), d->qpos);
    mj_kinematics(rb.model.get(), d.get());
    std::vector<ContactPoint> all;
    body_support_points(rb.model.get(), d.get(), std::vector<std::uint8_t>(1, 1), 10.0, all);
    ASSERT_FALSE(all.empty());
    double lowest = 10;
    for (const ContactPoint& p : all) lowest = std::min(lowest, contact_world_sole(d.get(), p)[2]);
    for (auto& fr : m.frames) fr.root_pos[2] -= lowest;
  }
  const Stage1Result r = run(m);
  EXPECT_FALSE(has(r, "upside_down")) << all(r);
  EXPECT_DOUBLE_EQ(r.body_support_fraction, 1.0);
  EXPECT_LT(r.residual_g_mean, 0.05);
  Stage1Config feet_only;
  feet_only.body_support_height_m = 0;
  // The heels touch the floor too, but they alone cannot hold a lying body.
  EXPECT_GT(run(m, feet_only).residual_g_mean, 0.2);
}

TEST_F(Stage1, NanInAHandBuiltMotionIsAViolation) {
  Motion m = standing(1.0);
  m.frames[7].joints[2] = NAN;  // bypasses the reader, as a generator might
  m.frames[9].root_pos[0] = NAN;
  const Stage1Result r = run(m);
  EXPECT_TRUE(has(r, "non_finite", 7)) << all(r);
  EXPECT_TRUE(has(r, "non_finite", 9)) << all(r);
}

TEST_F(Stage1, SlidingWithPlantedFeetSkates) {
  // Root moving at 1 m/s along x after a 0.3 s ramp from t = 0.5 s, joints as planted.
  const Motion m = standing(3.0, [](MotionFrame& f, double t) {
    const double s = std::max(0.0, t - 0.5);
    f.root_pos[0] += s < 0.3 ? s * s / 0.6 : 0.15 + (s - 0.3);
  });
  const Stage1Result r = run(m);
  EXPECT_TRUE(r.kinematic_ok) << all(r);
  EXPECT_GT(r.foot_skate_cm_s, 60.0);
}

TEST_F(Stage1, SkateReadsTheStanceCoreNotAFewFastFrames) {
  // Planted feet (no flags: contact inferred) with a 10 cm shuffle over 3 frames at t = 1 s and a
  // one-frame 1 cm capture jitter at t = 2 s: a plain mean over the static frames reads ~3.6 cm/s, the
  // stance core (the median over ±skate_median_half_s within the contact) ignores them.
  const Motion m = standing(3.0, [](MotionFrame& f, double t) {
    const int i = static_cast<int>(std::lround(t * 30));
    f.root_pos[0] += i < 30 ? 0.0 : std::min(3, i - 29) * 0.1 / 3;
    if (i == 60) f.root_pos[1] += 0.01;
  });
  EXPECT_LT(run(m).foot_skate_cm_s, 0.5);
  Stage1Config plain;
  plain.skate_median_half_s = 0;  // a window of one frame: the plain mean
  EXPECT_GT(run(m, plain).foot_skate_cm_s, 2.0);
}

TEST_F(Stage1, ResampledDynamicsAgreeOnStanding) {
  Stage1Config c;
  c.id_rate_hz = 100;
  const Stage1Result r = run(standing(1.0), c);
  EXPECT_EQ(r.series.time_s.size(), 101u);
  EXPECT_LT(r.residual_g_peak, 0.01);
}

TEST_F(Stage1, Deterministic) {
  const Motion m = standing(2.0, [](MotionFrame& f, double t) { f.joints[0] += 0.2 * std::sin(3 * t); f.root_pos[2] -= 0.02 * std::sin(3 * t); });
  const Stage1Result a = run(m), b = run(m);
  EXPECT_EQ(a.series.residual_g, b.series.residual_g);
  EXPECT_EQ(a.series.joint_torque, b.series.joint_torque);
  EXPECT_EQ(a.foot_skate_cm_s, b.foot_skate_cm_s);
}

TEST_F(Stage1, TimeWarpedMotionNeedsMoreThanTheMotorsGive) {
  // A deep squat (hips, knees, ankles) at 0.25 Hz, then the same played 10× faster.
  const Stage1Result slow = run(standing(4.0, squat(0.25))), fast = run(standing(4.0, squat(2.5)));
  EXPECT_GT(fast.torque_ratio_window_peak, 1.5 * slow.torque_ratio_window_peak);
  EXPECT_GT(fast.residual_g_window_peak, slow.residual_g_window_peak);
}

TEST_F(Stage1, TorqueBeyondTheMotorsOnAverageIsAViolation) {
  // The same deep squat at 0.25 Hz and at 2.5 Hz (a 10× time warp): the warp needs more torque on average
  // over torque_window_s, and a limit between the two rejects it alone. (The G1's knees and hips are
  // strong for its mass: even this warp stays inside them — its residual catches it, the test above.)
  const Motion slow_m = standing(4.0, squat(0.25)), fast_m = standing(4.0, squat(2.5));
  const double slow = windowed_torque(run(slow_m)), fast = windowed_torque(run(fast_m));
  EXPECT_GT(fast, 1.3 * slow);
  EXPECT_LT(fast, Stage1Config{}.max_window_torque_ratio);
  Stage1Config between;
  between.max_window_torque_ratio = 0.5 * (slow + fast);
  EXPECT_FALSE(has(run(slow_m, between), "torque_window"));
  EXPECT_TRUE(has(run(fast_m, between), "torque_window"));
}

TEST_F(Stage1, TorqueRuleReadsTheWindowedMean) {
  // Standing holds a steady gravity torque: a limit below it breaks the rule, one just above does not.
  const Motion m = standing(2.0);
  const double held = windowed_torque(run(m));
  ASSERT_GT(held, 0.0);
  Stage1Config strict;
  strict.max_window_torque_ratio = 0.5 * held;
  EXPECT_TRUE(has(run(m, strict), "torque_window"));
  strict.max_window_torque_ratio = 1.01 * held;
  EXPECT_FALSE(has(run(m, strict), "torque_window"));
}

TEST_F(Stage1, TorqueRuleNamesTheMotionFrameWhenTheDynamicsResample) {
  // Standing still, then a fast squat from 2 s (frame 60 at 30 fps): the worst torque window lies in the
  // squat. With the dynamics resampled at 4× the frame rate, the reasons must still name motion frames
  // (the last is 118), not inverse-dynamics samples (the squat starts at sample 240 there).
  const Motion m = standing(3.93, [](MotionFrame& f, double t) {
    if (t >= 2.0) squat(2.5)(f, t - 2.0);
  });
  Stage1Config c;
  c.id_rate_hz = 4 * m.fps;
  c.max_window_torque_ratio = 0.5 * windowed_torque(run(m, c));
  const Stage1Result r = run(m, c);
  const KinematicViolation* worst = nullptr;
  for (const auto& v : r.violations) {
    if (v.code != "torque_window") continue;
    EXPECT_LT(v.frame, static_cast<int>(m.frames.size())) << v.reason();
    if (!worst || v.value > worst->value) worst = &v;
  }
  ASSERT_NE(worst, nullptr);
  EXPECT_GE(worst->frame, 50) << worst->reason();
}

TEST_F(Stage1, TheSmoothingFitReadsForcesNotJitter) {
  // Alternating ±6 mm root jitter at 30 fps: ±2.2 g by raw differences, the downward half of which no
  // contact can pull; the dynamics on the 8 Hz fit see almost none of it.
  const Motion m = standing(2.0, [](MotionFrame& f, double t) {
    f.root_pos[2] += (static_cast<int>(std::lround(t * 30)) % 2 ? 0.006 : -0.006);
  });
  Stage1Config raw_config;
  raw_config.smoothing_cutoff_hz = 0;  // central differences of the raw frames
  const Stage1Result raw = run(m, raw_config), fit = run(m);
  EXPECT_GT(raw.residual_g_mean, 0.3);
  EXPECT_LT(fit.residual_g_mean, 0.1 * raw.residual_g_mean);
  EXPECT_TRUE(fit.kinematic_ok) << all(fit);
  EXPECT_GT(fit.smoothing_cutoff_hz, 5.0);
  EXPECT_LE(fit.smoothing_cutoff_hz, 8.0);
}

TEST_F(Stage1, WrongJointCountIsAnError) {
  Motion m = testing::synthetic_motion(5, 23);
  MotionLimits lim;
  lim.expected_joints = 23;
  m = validate_motion(m, lim).value();
  auto r = run_stage1(robot(), m);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "stage1_joint_count");
}

TEST_F(Stage1, FeasibleZooWalkHasSmallResidualAndNoSkateWithOrWithoutFlags) {
  auto walk = make_feasible(robot(), "walk_0.5");
  ASSERT_TRUE(walk.ok()) << walk.error().code;
  Motion bare = *walk;
  for (auto& f : bare.frames) f.contacts.reset();
  for (const Motion* m : {&*walk, &bare}) {
    const Stage1Result r = run(*m);
    EXPECT_TRUE(r.kinematic_ok) << all(r);
    EXPECT_LT(r.residual_g_mean, 0.05);
    EXPECT_LT(r.residual_g_window_peak, 0.1);
    EXPECT_LT(r.foot_skate_cm_s, 1.0);  // the swing foot skimming the floor is not skate
    EXPECT_LT(r.peak_torque_ratio_max, 1.2);
  }
}

// Contact dynamics alone: the nominal standing pose on both feet.
TEST_F(Stage1, ContactDynamicsOfStandingBalanceGravity) {
  const Robot& rb = robot();
  const QposLayout l = qpos_layout(rb).value();
  const ContactLayout cl = contact_layout(rb).value();
  std::vector<double> qpos = l.qpos0, zero(static_cast<std::size_t>(l.nv), 0.0);
  const NominalPose& p = rb.profile.nominal_pose;
  std::copy(p.root_pos.begin(), p.root_pos.end(), qpos.begin() + l.root_qpos_adr);
  std::copy(p.root_quat_wxyz.begin(), p.root_quat_wxyz.end(), qpos.begin() + l.root_qpos_adr + 3);
  for (std::size_t j = 0; j < p.joints.size(); ++j) qpos[static_cast<std::size_t>(l.joint_qpos_adr[j])] = p.joints[j];
  DataPtr d = make_data(rb.model.get());
  ContactDynamics cd(rb.model.get(), l);
  const double mg = rb.total_mass * 9.81;
  const auto& r = cd.solve(d.get(), qpos.data(), zero.data(), zero.data(), cl.points);
  EXPECT_NEAR(r.base_needed[2], mg, 1e-6 * mg);
  EXPECT_NEAR(r.normal_force_n, mg, 1e-3 * mg);
  EXPECT_LT(r.residual_force_n, 1e-3 * mg);
  for (std::size_t k = 0; k < cl.points.size(); ++k) {
    const double* f = r.contact_force.data() + 3 * k;
    EXPECT_GE(f[2], -1e-12);
    EXPECT_LE(std::hypot(f[0], f[1]), 0.6 * std::sqrt(2.0) * f[2] + 1e-9);  // inside the 4-edge pyramid
  }
  // No contacts: the residual is the whole gravity wrench, the joint torques hold the limbs.
  const auto& air = cd.solve(d.get(), qpos.data(), zero.data(), zero.data(), {});
  EXPECT_NEAR(air.residual_force_n, mg, 1e-6 * mg);
  EXPECT_TRUE(air.contact_force.empty());
}

}  // namespace
}  // namespace han::validator
