// Splines and resampling (resample.h): polynomial reproduction, analytic velocities, MuJoCo's free-joint
// velocity convention.
#include <gtest/gtest.h>

#include <cmath>

#include "han/validator/motion_io.h"
#include "resample.h"
#include "test_motion_util.h"

namespace han::validator {
namespace {

class Resample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new Robot(testing::project_g1()); }
  static void TearDownTestSuite() { delete robot_; }
  static const Robot& robot() { return *robot_; }
  static QposLayout layout() { return qpos_layout(robot()).value(); }
  static Robot* robot_;
};
Robot* Resample::robot_ = nullptr;

using Fn = double (*)(double);

// A motion whose root position and joint j follow given functions of time; the root rotates about the
// axis `tilt` applied first, then about the body's own z at `yaw_rate`.
Motion motion_of(int frames, double fps, Fn pos, Fn joint, double yaw_rate = 0, double tilt_x = 0) {
  Motion m;
  m.fps = fps;
  m.joint_count = 29;
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    MotionFrame f;
    f.root_pos = {pos(t), 2 * pos(t), 0.8 + 0.1 * pos(t)};
    const double a = yaw_rate * t;
    // q = q_x(tilt) ⊗ q_z(a)
    const double cx = std::cos(tilt_x / 2), sx = std::sin(tilt_x / 2), cz = std::cos(a / 2), sz = std::sin(a / 2);
    f.root_quat_wxyz = {cx * cz, sx * cz, -sx * sz, cx * sz};
    for (int j = 0; j < 29; ++j) f.joints.push_back((1 + 0.1 * j) * joint(t));
    m.frames.push_back(f);
  }
  return validate_motion(m, {}).value();
}

double cubic(double t) { return 0.3 - 0.5 * t + 0.8 * t * t - 0.25 * t * t * t; }
double cubic_d(double t) { return -0.5 + 1.6 * t - 0.75 * t * t; }
double cubic_dd(double t) { return 1.6 - 1.5 * t; }
double sine(double t) { return 0.4 * std::sin(3.0 * t); }

TEST_F(Resample, CubicPolynomialsAreReproducedBetweenFrames) {
  const Motion m = motion_of(31, 30, cubic, cubic);
  const MotionSpline s(m, layout());
  std::vector<double> q(static_cast<std::size_t>(robot().model->nq));
  const QposLayout l = layout();
  for (double t = 0; t <= 1.0; t += 0.0123) {
    s.eval_qpos(t, q.data());
    EXPECT_NEAR(q[l.root_qpos_adr + 0], cubic(t), 1e-12);
    EXPECT_NEAR(q[l.root_qpos_adr + 1], 2 * cubic(t), 1e-12);
    EXPECT_NEAR(q[l.joint_qpos_adr[3]], 1.3 * cubic(t), 1e-12);
    EXPECT_NEAR(q[l.joint_qpos_adr[28]], 3.8 * cubic(t), 1e-12);
  }
}

TEST_F(Resample, FrameValuesAreInterpolatedExactly) {
  const Motion m = motion_of(20, 30, sine, sine, 2.0, 0.4);
  const MotionSpline s(m, layout());
  std::vector<double> q(static_cast<std::size_t>(robot().model->nq));
  const QposLayout l = layout();
  for (int i = 0; i < 20; ++i) {
    s.eval_qpos(i / 30.0, q.data());
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(q[l.root_qpos_adr + 3 + c], m.frames[i].root_quat_wxyz[c], 1e-12);
    EXPECT_NEAR(q[l.joint_qpos_adr[5]], m.frames[i].joints[5], 1e-12);
  }
}

TEST_F(Resample, TwoAndThreeFramesInterpolateLinearlyAndQuadratically) {
  auto lin = [](double t) { return 1.0 + 2.0 * t; };
  auto quad = [](double t) { return 1.0 + 2.0 * t - 3.0 * t * t; };
  const QposLayout l = layout();
  std::vector<double> q(static_cast<std::size_t>(robot().model->nq));
  MotionSpline two(motion_of(2, 10, lin, lin), l);
  two.eval_qpos(0.05, q.data());
  EXPECT_NEAR(q[l.joint_qpos_adr[0]], lin(0.05), 1e-12);
  MotionSpline three(motion_of(3, 10, quad, quad), l);
  three.eval_qpos(0.137, q.data());
  EXPECT_NEAR(q[l.joint_qpos_adr[0]], quad(0.137), 1e-12);
}

TEST_F(Resample, VelocitiesAndAccelerationsOfAPolynomial) {
  const Motion m = motion_of(61, 30, cubic, cubic);
  auto s = resample(m, layout(), robot().model.get(), 500);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->count, 1001);
  const QposLayout l = layout();
  for (int k = 1; k + 1 < s->count; k += 7) {
    const double t = s->time_at(k);
    EXPECT_NEAR(s->qvel_at(k)[l.root_dof_adr + 0], cubic_d(t), 1e-5);
    EXPECT_NEAR(s->qvel_at(k)[l.joint_dof_adr[2]], 1.2 * cubic_d(t), 1e-5);
    EXPECT_NEAR(s->qacc_at(k)[l.root_dof_adr + 1], 2 * cubic_dd(t), 1e-6);
    EXPECT_NEAR(s->qacc_at(k)[l.joint_dof_adr[2]], 1.2 * cubic_dd(t), 1e-6);
  }
}

TEST_F(Resample, VelocitiesOfASinusoidMatchAnalytically) {
  const Motion m = motion_of(301, 60, sine, sine);  // 5 s at 60 fps, resampled at 500 Hz
  auto s = resample(m, layout(), robot().model.get(), 500);
  ASSERT_TRUE(s.ok());
  const QposLayout l = layout();
  for (int k = 50; k + 50 < s->count; k += 13) {
    const double t = s->time_at(k);
    EXPECT_NEAR(s->qpos_at(k)[l.joint_qpos_adr[0]], 0.4 * std::sin(3 * t), 1e-5);
    EXPECT_NEAR(s->qvel_at(k)[l.joint_dof_adr[0]], 1.2 * std::cos(3 * t), 2e-4);
    EXPECT_NEAR(s->qacc_at(k)[l.joint_dof_adr[0]], -3.6 * std::sin(3 * t), 5e-3);
    EXPECT_NEAR(s->qvel_at(k)[l.root_dof_adr + 2], 0.1 * 1.2 * std::cos(3 * t), 2e-4);
  }
}

// The body spins about its own z axis after a 90° tilt about x: in the body (local) frame ω = (0,0,ω),
// in the world frame (0,−ω,0). MuJoCo's free joint uses the local one.
TEST_F(Resample, RootAngularVelocityIsInTheLocalFrameAsMujocoExpects) {
  const double w = 1.5;
  const Motion m = motion_of(91, 30, [](double) { return 0.0; }, [](double) { return 0.0; }, w, M_PI / 2);
  auto s = resample(m, layout(), robot().model.get(), 200);
  ASSERT_TRUE(s.ok());
  const QposLayout l = layout();
  for (int k = 20; k + 20 < s->count; k += 17) {
    const double* v = s->qvel_at(k) + l.root_dof_adr;
    EXPECT_NEAR(v[3], 0, 1e-4);
    EXPECT_NEAR(v[4], 0, 1e-4);
    EXPECT_NEAR(v[5], w, 1e-4);
    EXPECT_NEAR(s->qacc_at(k)[l.root_dof_adr + 5], 0, 1e-2);
  }
  // And integrating qvel with MuJoCo over one step lands on the next sample.
  std::vector<double> q(s->qpos_at(40), s->qpos_at(40) + s->nq);
  mj_integratePos(robot().model.get(), q.data(), s->qvel_at(40), 1.0 / s->rate_hz);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(q[l.root_qpos_adr + 3 + c], s->qpos_at(41)[l.root_qpos_adr + 3 + c], 1e-6);
}

TEST_F(Resample, RejectsABadRate) {
  const Motion m = motion_of(5, 30, sine, sine);
  EXPECT_EQ(resample(m, layout(), robot().model.get(), 0).error().code, "resample_bad_rate");
  EXPECT_EQ(resample(m, layout(), robot().model.get(), NAN).error().code, "resample_bad_rate");
}

}  // namespace
}  // namespace han::validator
