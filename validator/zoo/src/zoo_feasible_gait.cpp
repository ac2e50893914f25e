// Stepping motions: a footstep plan (zoo_gait.h), its ZMP reference turned into a CoM trajectory by
// preview control (zoo_preview.h) on the robot's measured CoM height, then whole-body IK per frame.
#include <cmath>

#include "han/validator/zoo.h"
#include "mujoco_env.h"
#include "zoo_build.h"
#include "zoo_feasible.h"
#include "zoo_preview.h"
#include "zoo_smooth.h"

namespace han::validator::zoo {
namespace {

constexpr int kSubsteps = 4;         // preview-control samples per frame (120 Hz at 30 fps)
constexpr double kPreviewS = 1.6;    // look-ahead, about three steps
constexpr double kStartS = 1.0;      // standing before the first weight shift
constexpr double kRestS = 1.0;       // standing after the last one
constexpr double kToeOffRad = 0.35;   // heel-up pitch of the trailing foot while walking
constexpr double kGaitCrouchM = 0.03;  // root lower than the nominal stance while stepping in place

Result<Motion> solve_gait(const ZooBody& body, const GaitPlan& plan, double T, double crouch_m = kGaitCrouchM) {
  const double root_z = body.stand_height - crouch_m;
  auto height = standing_com_height(body, root_z);
  if (!height) return height.error();
  const double dt = 1.0 / (kZooFps * kSubsteps);
  const ZmpPreview preview(dt, *height, kPreviewS, gravity_of(body.robot->model.get()));
  const auto frames = static_cast<std::size_t>(std::lround(T * kZooFps));
  std::vector<Eigen::Vector2d> zmp_ref;
  for (std::size_t k = 0; k <= frames * kSubsteps; ++k) zmp_ref.push_back(plan.at(static_cast<double>(k) * dt).zmp);
  const std::vector<Eigen::Vector2d> com = preview.com_trajectory(zmp_ref);
  return solve_timeline(body, T, [&](double t) {
    const auto i = static_cast<std::size_t>(std::lround(t * kZooFps));
    return gait_targets(body, plan.at(t), com[i * kSubsteps], root_z);
  });
}

// Whether one more step (and the closing step and the final shift) still fits before `T`.
bool room_for_step(const GaitPlan& plan, double T, int extra_steps) {
  const GaitTiming& tm = plan.timing();
  const double next = (plan.steps() == 0 ? tm.first_shift_s : tm.double_s) + tm.single_s;
  const double more = extra_steps * (tm.double_s + tm.single_s);
  return plan.end() + next + more + tm.last_shift_s + kRestS <= T;
}

GaitTiming timing_for_step(double step_s, double clearance) {
  GaitTiming tm;
  tm.single_s = 0.8 * step_s;
  tm.double_s = 0.2 * step_s;
  tm.clearance_m = clearance;
  return tm;
}

}  // namespace

Result<Motion> build_step_in_place(const ZooBody& body, double T) {
  GaitPlan plan(body, body.stance, kStartS, timing_for_step(0.7, 0.07));
  for (int foot = 0; room_for_step(plan, T, 0); foot = 1 - foot) plan.step(foot, plan.feet()[foot]);
  plan.finish(T);
  return solve_gait(body, plan, T);
}

Result<Motion> build_turn_in_place(const ZooBody& body, double T) {
  constexpr double kTurnPerPair = kPi / 8;  // 22.5°: four pairs make a quarter turn
  GaitPlan plan(body, body.stance, kStartS, timing_for_step(0.75, 0.06));
  const Eigen::Vector2d c(0.5 * (body.stance[0].x + body.stance[1].x), 0.5 * (body.stance[0].y + body.stance[1].y));
  const auto turned = [&](int foot, double yaw) {
    const Eigen::Vector2d p = c + Eigen::Rotation2Dd(yaw) * (Eigen::Vector2d(body.stance[foot].x, body.stance[foot].y) - c);
    return FootPlacement{p.x(), p.y(), yaw};
  };
  double yaw = 0;
  // A quarter turn in the default 10 s; a longer motion keeps turning.
  while (room_for_step(plan, T, 1) && (yaw < kPi / 2 - 1e-9 || T > kZooDefaultDurationS)) {
    yaw += kTurnPerPair;
    plan.step(0, turned(0, yaw));  // the left foot opens the turn, the right one closes it
    plan.step(1, turned(1, yaw));
  }
  plan.finish(T);
  return solve_gait(body, plan, T);
}

Result<Motion> build_walk(const ZooBody& body, double T, double speed) {
  // Faster walking takes both longer and quicker steps, as people (and the G1's controllers) do.
  const double step_s = speed <= 0.35 ? 0.6 : (speed <= 0.6 ? 0.5 : 0.42);
  const double length = speed * step_s;
  // Longer steps need a lower root so that the trailing leg is not stretched straight, and a heel
  // raised before lift-off so that its ankle stays inside its dorsiflexion range.
  const double crouch = 0.035 + 0.045 * speed;
  GaitTiming tm = timing_for_step(step_s, 0.06);
  tm.toe_off_rad = kToeOffRad;
  GaitPlan plan(body, body.stance, kStartS, tm);
  int foot = 0;
  for (; room_for_step(plan, T, 1); foot = 1 - foot) {
    FootPlacement to = plan.feet()[foot];
    to.x = plan.feet()[1 - foot].x + length;
    plan.step(foot, to);
  }
  FootPlacement closing = plan.feet()[foot];
  closing.x = plan.feet()[1 - foot].x;
  plan.step(foot, closing);
  plan.finish(T);
  return solve_gait(body, plan, T, crouch);
}

}  // namespace han::validator::zoo
