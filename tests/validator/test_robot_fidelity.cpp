// Differential test: the project's G1 MJCF against the published reference model (HAN_G1_REFERENCE):
// same tree, same joint figures, same masses and inertias, and the same body positions at 200 random
// configurations. Torque limits are checked against SPEC §4.2 (the SPEC wins over the reference).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "mujoco_env.h"
#include "han/validator/robot.h"

namespace hv = han::validator;

namespace {

constexpr double kPosTol = 0.002;  // m, the bar for body positions
constexpr int kConfigs = 200;

class G1Fidelity : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* ref = std::getenv("HAN_G1_REFERENCE");
    if (ref == nullptr || *ref == '\0') {
      GTEST_FAIL() << "HAN_G1_REFERENCE is not set: it must name the reference g1.xml "
                      "(../shared/reference/unitree_g1/g1.xml); CTest sets it.";
    }
    if (!std::filesystem::is_regular_file(ref)) {
      GTEST_FAIL() << "HAN_G1_REFERENCE names a missing file: " << ref;
    }
    auto ref_model = hv::load_mjcf(ref);
    ASSERT_TRUE(ref_model.ok()) << "reference does not load: " << ref_model.error().detail;
    ref_ = *ref_model;
    auto robot = hv::load_robot(HAN_ROBOTS_DIR, "unitree_g1");
    ASSERT_TRUE(robot.ok()) << robot.error().field << ": " << robot.error().detail;
    robot_ = std::move(*robot);
    ours_ = robot_.model.get();
  }

  int ref_id(mjtObj type, const mjModel* from, int id) const {
    return mj_name2id(ref_.get(), type, mj_id2name(from, type, id));
  }

  hv::Robot robot_;
  const mjModel* ours_ = nullptr;
  hv::ModelPtr ref_;
};

double spec_limit(const std::string& joint) {
  static const std::map<std::string, double> kLimits = {
      {"hip_pitch", 88},   {"hip_roll", 139},    {"hip_yaw", 88},      {"knee", 139},
      {"ankle_pitch", 50}, {"ankle_roll", 50},   {"waist_yaw", 88},    {"waist_roll", 50},
      {"waist_pitch", 50}, {"shoulder_pitch", 25}, {"shoulder_roll", 25}, {"shoulder_yaw", 25},
      {"elbow", 25},       {"wrist_roll", 25},   {"wrist_pitch", 5},   {"wrist_yaw", 5}};
  std::string key = joint.substr(0, joint.size() - std::string("_joint").size());
  for (const char* side : {"left_", "right_"}) {
    if (key.rfind(side, 0) == 0) key = key.substr(std::string(side).size());
  }
  return kLimits.at(key);
}

double distance(const mjtNum* a, const mjtNum* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST_F(G1Fidelity, SameBodyTree) {
  ASSERT_EQ(ours_->nbody, ref_->nbody);
  for (int b = 1; b < ours_->nbody; ++b) {
    const int r = ref_id(mjOBJ_BODY, ours_, b);
    ASSERT_GE(r, 0) << "body " << mj_id2name(ours_, mjOBJ_BODY, b) << " is not in the reference";
    EXPECT_EQ(ref_id(mjOBJ_BODY, ours_, ours_->body_parentid[b]), ref_->body_parentid[r])
        << mj_id2name(ours_, mjOBJ_BODY, b);
  }
}

TEST_F(G1Fidelity, SameMassesAndInertias) {
  const double ours = mj_getTotalmass(ours_);
  const double ref = mj_getTotalmass(ref_.get());
  EXPECT_LE(std::abs(ours - ref), 0.005 * ref) << "ours " << ours << " kg, reference " << ref << " kg";
  EXPECT_NEAR(robot_.total_mass, ours, 1e-12);
  for (int b = 1; b < ours_->nbody; ++b) {
    const int r = ref_id(mjOBJ_BODY, ours_, b);
    ASSERT_GE(r, 0);
    const char* name = mj_id2name(ours_, mjOBJ_BODY, b);
    EXPECT_NEAR(ours_->body_mass[b], ref_->body_mass[r], 1e-9) << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ours_->body_ipos[3 * b + k], ref_->body_ipos[3 * r + k], 1e-9) << name;
      EXPECT_NEAR(ours_->body_inertia[3 * b + k], ref_->body_inertia[3 * r + k], 1e-12) << name;
    }
    // Quaternions q and −q are the same frame.
    const double dot = mju_dot(ours_->body_iquat + 4 * b, ref_->body_iquat + 4 * r, 4);
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-9) << name;
  }
}

TEST_F(G1Fidelity, SameJointFigures) {
  ASSERT_EQ(ours_->njnt, ref_->njnt);
  for (int j = 0; j < ours_->njnt; ++j) {
    const int r = ref_id(mjOBJ_JOINT, ours_, j);
    const char* name = mj_id2name(ours_, mjOBJ_JOINT, j);
    ASSERT_GE(r, 0) << "joint " << name << " is not in the reference";
    EXPECT_EQ(ours_->jnt_type[j], ref_->jnt_type[r]) << name;
    if (ours_->jnt_type[j] == mjJNT_FREE) continue;
    EXPECT_EQ(ours_->jnt_limited[j], ref_->jnt_limited[r]) << name;
    for (int k = 0; k < 2; ++k) EXPECT_DOUBLE_EQ(ours_->jnt_range[2 * j + k], ref_->jnt_range[2 * r + k]) << name;
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(ours_->jnt_axis[3 * j + k], ref_->jnt_axis[3 * r + k]) << name;
    const int dof = ours_->jnt_dofadr[j];
    const int rdof = ref_->jnt_dofadr[r];
    EXPECT_DOUBLE_EQ(ours_->dof_armature[dof], ref_->dof_armature[rdof]) << name;
    EXPECT_DOUBLE_EQ(ours_->dof_damping[dof], ref_->dof_damping[rdof]) << name;
    EXPECT_DOUBLE_EQ(ours_->dof_frictionloss[dof], ref_->dof_frictionloss[rdof]) << name;
  }
}

TEST_F(G1Fidelity, TorqueMotorsHaveSpecLimits) {
  ASSERT_EQ(robot_.actuator_ids.size(), 29u);
  for (std::size_t i = 0; i < 29; ++i) {
    const std::string& joint = robot_.profile.joints[i];
    const double limit = spec_limit(joint);
    const int a = robot_.actuator_ids[i];
    EXPECT_EQ(robot_.profile.torque_limits[i], limit) << joint;
    EXPECT_EQ(ours_->actuator_gaintype[a], mjGAIN_FIXED) << joint;
    EXPECT_EQ(ours_->actuator_biastype[a], mjBIAS_NONE) << joint;
    EXPECT_EQ(ours_->actuator_gear[6 * a], 1.0) << joint;
    EXPECT_EQ(ours_->actuator_forcerange[2 * a], -limit) << joint;
    EXPECT_EQ(ours_->actuator_forcerange[2 * a + 1], limit) << joint;
    EXPECT_EQ(ours_->actuator_ctrlrange[2 * a], -limit) << joint;
    EXPECT_EQ(ours_->actuator_ctrlrange[2 * a + 1], limit) << joint;
  }
}

TEST_F(G1Fidelity, NoMeshesAndPrimitiveGeomsOnly) {
  EXPECT_EQ(ours_->nmesh, 0);
  for (int g = 0; g < ours_->ngeom; ++g) {
    const int t = ours_->geom_type[g];
    EXPECT_TRUE(t == mjGEOM_PLANE || t == mjGEOM_SPHERE || t == mjGEOM_CAPSULE || t == mjGEOM_BOX ||
                t == mjGEOM_CYLINDER)
        << "geom " << g;
  }
  EXPECT_EQ(ours_->opt.timestep, 0.002);
  EXPECT_EQ(ours_->opt.integrator, mjINT_IMPLICIT);
}

// The published foot spheres and ours: same bodies, positions, radii and friction.
TEST_F(G1Fidelity, SameFootSpheres) {
  auto feet = [](const mjModel* m) {
    std::vector<std::tuple<std::string, double, double, double, double, double>> out;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] != mjGEOM_SPHERE) continue;
      const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
      if (body.find("ankle_roll") == std::string::npos) continue;
      out.emplace_back(body, m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2],
                       m->geom_size[3 * g], m->geom_friction[3 * g]);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto ours = feet(ours_);
  EXPECT_EQ(ours.size(), 8u);
  EXPECT_EQ(ours, feet(ref_.get()));
}

TEST_F(G1Fidelity, BodyPositionsMatchAtRandomConfigurations) {
  hv::DataPtr d_ours = hv::make_data(ours_);
  hv::DataPtr d_ref = hv::make_data(ref_.get());
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  double worst = 0;
  std::string worst_body;
  for (int c = 0; c < kConfigs; ++c) {
    mjtNum root[7] = {2 * unit(rng) - 1, 2 * unit(rng) - 1, 0.3 + unit(rng), gauss(rng), gauss(rng),
                      gauss(rng), gauss(rng)};
    mju_normalize4(root + 3);
    mju_copy(d_ours->qpos, root, 7);
    mju_copy(d_ref->qpos, root, 7);
    for (int j = 1; j < ours_->njnt; ++j) {
      const double lo = ours_->jnt_range[2 * j];
      const double q = lo + (ours_->jnt_range[2 * j + 1] - lo) * unit(rng);
      d_ours->qpos[ours_->jnt_qposadr[j]] = q;
      d_ref->qpos[ref_->jnt_qposadr[ref_id(mjOBJ_JOINT, ours_, j)]] = q;
    }
    mj_kinematics(ours_, d_ours.get());
    mj_kinematics(ref_.get(), d_ref.get());
    for (int b = 1; b < ours_->nbody; ++b) {
      const int r = ref_id(mjOBJ_BODY, ours_, b);
      const double e = std::max(distance(d_ours->xpos + 3 * b, d_ref->xpos + 3 * r),
                                distance(d_ours->xipos + 3 * b, d_ref->xipos + 3 * r));
      if (e > worst) {
        worst = e;
        worst_body = mj_id2name(ours_, mjOBJ_BODY, b);
      }
    }
  }
  RecordProperty("worst_body_error_m", std::to_string(worst));
  std::printf("worst body/COM position error over %d configurations: %.3g m (%s)\n", kConfigs, worst,
              worst_body.c_str());
  EXPECT_LE(worst, kPosTol) << worst_body;
}
