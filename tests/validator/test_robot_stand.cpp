// Sanity of the dynamics figures: at the profile's nominal pose the foot spheres touch the floor, and a
// plain joint PD holds the G1 upright for 2 s of simulation (masses, contacts and motors are sane).
#include <cmath>

#include <gtest/gtest.h>

#include "mujoco_env.h"
#include "han/validator/robot.h"

namespace hv = han::validator;

namespace {

constexpr double kKp = 300;  // N·m/rad
constexpr double kKd = 10;   // N·m·s/rad

hv::Robot load_g1() {
  auto r = hv::load_robot(HAN_ROBOTS_DIR, "unitree_g1");
  if (!r.ok()) throw std::runtime_error(r.error().field + ": " + r.error().detail);
  return std::move(*r);
}

void set_nominal(const hv::Robot& robot, mjData* d) {
  const auto& pose = robot.profile.nominal_pose;
  for (int k = 0; k < 3; ++k) d->qpos[k] = pose.root_pos[k];
  for (int k = 0; k < 4; ++k) d->qpos[3 + k] = pose.root_quat_wxyz[k];
  for (std::size_t i = 0; i < pose.joints.size(); ++i) d->qpos[robot.joint_qpos_adr[i]] = pose.joints[i];
}

double lowest_sole(const hv::Robot& robot, const mjData* d) {
  double low = 1e9;
  for (int f = 0; f < 2; ++f) {
    for (int s : robot.foot_site_ids[f]) low = std::min(low, d->site_xpos[3 * s + 2] - robot.profile.feet[f].site_radius);
  }
  return low;
}

}  // namespace

TEST(RobotStand, NominalPoseHasFlatFeetOnTheFloor) {
  const hv::Robot robot = load_g1();
  hv::DataPtr d = hv::make_data(robot.model.get());
  set_nominal(robot, d.get());
  mj_kinematics(robot.model.get(), d.get());
  for (int f = 0; f < 2; ++f) {
    for (int s : robot.foot_site_ids[f]) {
      EXPECT_NEAR(d->site_xpos[3 * s + 2] - robot.profile.feet[f].site_radius, 0.0, 0.001)
          << mj_id2name(robot.model.get(), mjOBJ_SITE, s);
    }
  }
}

TEST(RobotStand, JointPdHoldsTheNominalPoseForTwoSeconds) {
  const hv::Robot robot = load_g1();
  const mjModel* m = robot.model.get();
  hv::DataPtr d = hv::make_data(m);
  set_nominal(robot, d.get());
  mj_forward(m, d.get());
  const double z0 = d->xpos[3 * robot.root_body_id + 2];
  const auto& target = robot.profile.nominal_pose.joints;
  const int steps = static_cast<int>(std::lround(2.0 / m->opt.timestep));
  double worst_dz = 0;
  for (int t = 0; t < steps; ++t) {
    for (std::size_t i = 0; i < target.size(); ++i) {
      const double q = d->qpos[robot.joint_qpos_adr[i]];
      const double qd = d->qvel[robot.joint_dof_adr[i]];
      d->ctrl[robot.actuator_ids[i]] = kKp * (target[i] - q) - kKd * qd;  // clamped by ctrlrange
    }
    mj_step(m, d.get());
    worst_dz = std::max(worst_dz, std::abs(d->xpos[3 * robot.root_body_id + 2] - z0));
  }
  EXPECT_LT(worst_dz, 0.05);
  const double up = d->xmat[9 * robot.root_body_id + 8];  // z·z of the pelvis frame
  EXPECT_GT(up, std::cos(0.1));
  // Only the foot spheres carry it: no other link touches the floor.
  int foot_contacts = 0;
  for (int c = 0; c < d->ncon; ++c) {
    for (int g : {d->contact[c].geom1, d->contact[c].geom2}) {
      const int body = m->geom_bodyid[g];
      if (body == 0) continue;
      EXPECT_TRUE(body == robot.foot_body_ids[0] || body == robot.foot_body_ids[1])
          << mj_id2name(m, mjOBJ_BODY, body);
      ++foot_contacts;
    }
  }
  EXPECT_EQ(foot_contacts, 8);
  EXPECT_GT(lowest_sole(robot, d.get()), -0.005);  // sinks no more than the sphere radius
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "MuJoCo warning " << w;
}

// Unpowered, it collapses onto its link geoms (they collide with the floor) and settles without warnings.
TEST(RobotStand, LimpRobotComesToRestOnItsLinks) {
  const hv::Robot robot = load_g1();
  const mjModel* m = robot.model.get();
  hv::DataPtr d = hv::make_data(m);
  set_nominal(robot, d.get());
  for (int t = 0; t < static_cast<int>(std::lround(4.0 / m->opt.timestep)); ++t) mj_step(m, d.get());
  bool link_contact = false;
  for (int c = 0; c < d->ncon; ++c) {
    for (int g : {d->contact[c].geom1, d->contact[c].geom2}) {
      const int body = m->geom_bodyid[g];
      if (body != 0 && body != robot.foot_body_ids[0] && body != robot.foot_body_ids[1]) link_contact = true;
    }
  }
  EXPECT_TRUE(link_contact);
  const double z = d->xpos[3 * robot.root_body_id + 2];
  EXPECT_GT(z, 0.05);  // resting on its links, not sunk through the floor
  EXPECT_LT(z, 0.5);   // and it did fall
  EXPECT_LT(mju_norm(d->qvel, m->nv), 0.5);
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "MuJoCo warning " << w;
}
