// Differential test of the dynamics: the same joint-torque sequence on the project's G1 and on the
// published reference model (HAN_G1_REFERENCE, with the floor of its scene.xml) gives the same trajectory
// over 1 s, standing on the floor with self-collision off in both. Together with test_robot_fidelity's
// kinematics and inertias this is the claim of docs/robot_model.md: the models differ only in collision
// geometry. The torques come from a joint PD on our model toward the nominal pose plus a sine per joint,
// so every joint moves; they are then replayed open loop on both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mujoco_env.h"
#include "han/validator/robot.h"

namespace hv = han::validator;

namespace {

constexpr int kSteps = 500;          // 1 s at 2 ms
constexpr double kDynamicsPosTol = 0.001;    // m, worst body position difference over the second
constexpr double kJointTol = 0.002;  // rad

using MutableModel = std::unique_ptr<mjModel, hv::ModelDeleter>;

// Robot geoms collide with the floor only (the floor: the world body's plane); geoms that collide with
// nothing (the reference's visual meshes) stay that way.
void self_collision_off(mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const bool floor = m->geom_bodyid[g] == 0;
    m->geom_contype[g] = floor ? 0 : 1;
    m->geom_conaffinity[g] = floor ? 1 : 0;
  }
  m->opt.disableflags |= mjDSBL_ACTUATION;  // torques go in through qfrc_applied on both
}

struct Trajectory {
  std::vector<std::vector<double>> xpos;   // per step, tracked bodies (by name order of ours)
  std::vector<std::vector<double>> joints; // per step, profile joints
  bool only_feet_touch = true;
};

class G1Dynamics : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* ref = std::getenv("HAN_G1_REFERENCE");
    if (ref == nullptr || *ref == '\0') GTEST_FAIL() << "HAN_G1_REFERENCE is not set (CTest sets it)";
    const auto scene = std::filesystem::path(ref).parent_path() / "scene.xml";
    if (!std::filesystem::is_regular_file(scene)) GTEST_FAIL() << "reference scene missing: " << scene;
    auto ref_model = hv::load_mjcf(scene.string());
    ASSERT_TRUE(ref_model.ok()) << ref_model.error().detail;
    auto robot = hv::load_robot(HAN_ROBOTS_DIR, "unitree_g1");
    ASSERT_TRUE(robot.ok()) << robot.error().detail;
    robot_ = std::move(*robot);
    ours_.reset(mj_copyModel(nullptr, robot_.model.get()));
    ref_.reset(mj_copyModel(nullptr, ref_model->get()));
    self_collision_off(ours_.get());
    self_collision_off(ref_.get());
  }

  int joint_of(const mjModel* m, std::size_t j) const {
    return mj_name2id(m, mjOBJ_JOINT, robot_.profile.joints[j].c_str());
  }

  void start(const mjModel* m, mjData* d) const {
    mj_resetData(m, d);
    const auto& pose = robot_.profile.nominal_pose;
    const int free = m->jnt_qposadr[m->body_jntadr[mj_name2id(m, mjOBJ_BODY, robot_.profile.root_body.c_str())]];
    for (int k = 0; k < 3; ++k) d->qpos[free + k] = pose.root_pos[static_cast<std::size_t>(k)];
    for (int k = 0; k < 4; ++k) d->qpos[free + 3 + k] = pose.root_quat_wxyz[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < pose.joints.size(); ++j) d->qpos[m->jnt_qposadr[joint_of(m, j)]] = pose.joints[j];
    mj_forward(m, d);
  }

  // On our model: PD toward the nominal pose plus a sine per joint; returns the torques per step.
  std::vector<std::vector<double>> torque_sequence() const {
    hv::DataPtr d = hv::make_data(ours_.get());
    start(ours_.get(), d.get());
    std::vector<std::vector<double>> seq;
    const auto& pose = robot_.profile.nominal_pose;
    for (int s = 0; s < kSteps; ++s) {
      std::vector<double> tau(pose.joints.size());
      for (std::size_t j = 0; j < tau.size(); ++j) {
        const int jnt = joint_of(ours_.get(), j);
        const double lim = robot_.profile.torque_limits[j];
        const double e = pose.joints[j] - d->qpos[ours_->jnt_qposadr[jnt]];
        const double v = d->qvel[ours_->jnt_dofadr[jnt]];
        const double wave = 0.1 * lim * std::sin(2 * M_PI * (1.0 + 0.1 * static_cast<double>(j)) * s * 0.002);
        tau[j] = std::clamp(4 * lim * e - 0.2 * lim * v + wave, -lim, lim);
      }
      seq.push_back(tau);
      apply(ours_.get(), d.get(), tau);
      mj_step(ours_.get(), d.get());
    }
    return seq;
  }

  void apply(const mjModel* m, mjData* d, const std::vector<double>& tau) const {
    mju_zero(d->qfrc_applied, m->nv);
    for (std::size_t j = 0; j < tau.size(); ++j) d->qfrc_applied[m->jnt_dofadr[joint_of(m, j)]] = tau[j];
  }

  Trajectory replay(const mjModel* m, const std::vector<std::vector<double>>& seq) const {
    hv::DataPtr d = hv::make_data(m);
    start(m, d.get());
    Trajectory r;
    for (const auto& tau : seq) {
      apply(m, d.get(), tau);
      mj_step(m, d.get());
      std::vector<double> x, q;
      for (int b = 1; b < ours_->nbody; ++b) {
        const int id = mj_name2id(m, mjOBJ_BODY, mj_id2name(ours_.get(), mjOBJ_BODY, b));
        x.insert(x.end(), d->xpos + 3 * id, d->xpos + 3 * id + 3);
      }
      for (std::size_t j = 0; j < tau.size(); ++j) q.push_back(d->qpos[m->jnt_qposadr[joint_of(m, j)]]);
      for (int c = 0; c < d->ncon; ++c) {
        const int g = m->geom_bodyid[d->contact[c].geom1] == 0 ? d->contact[c].geom2 : d->contact[c].geom1;
        if (m->geom_type[g] != mjGEOM_SPHERE) r.only_feet_touch = false;
      }
      r.xpos.push_back(std::move(x));
      r.joints.push_back(std::move(q));
    }
    return r;
  }

  hv::Robot robot_;
  MutableModel ours_, ref_;
};

}  // namespace

TEST_F(G1Dynamics, SameTorquesGiveTheSameTrajectoryOverOneSecond) {
  const auto seq = torque_sequence();
  const Trajectory a = replay(ours_.get(), seq);
  const Trajectory b = replay(ref_.get(), seq);
  ASSERT_TRUE(a.only_feet_touch && b.only_feet_touch) << "only the foot spheres may touch the floor";
  double worst_x = 0, worst_q = 0, moved = 0;
  for (int s = 0; s < kSteps; ++s) {
    const auto k = static_cast<std::size_t>(s);
    for (std::size_t i = 0; i < a.xpos[k].size(); ++i) worst_x = std::max(worst_x, std::abs(a.xpos[k][i] - b.xpos[k][i]));
    for (std::size_t j = 0; j < a.joints[k].size(); ++j) {
      worst_q = std::max(worst_q, std::abs(a.joints[k][j] - b.joints[k][j]));
      moved = std::max(moved, std::abs(a.joints[k][j] - a.joints[0][j]));
    }
  }
  std::printf("1 s of the same torques: worst body position difference %.3g m, joint %.3g rad (joints moved up to %.3g rad)\n",
              worst_x, worst_q, moved);
  EXPECT_GT(moved, 0.02) << "the torque sequence must move the joints for the comparison to mean anything";
  EXPECT_LE(worst_x, kDynamicsPosTol);
  EXPECT_LE(worst_q, kJointTol);
}
