// The shipped G1 profile loads and binds; broken profiles fail with robot_profile_invalid naming the field.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <mujoco/mujoco.h>

#include "han/validator/robot.h"

namespace hv = han::validator;
using nlohmann::json;

namespace {

const std::string kRobots = HAN_ROBOTS_DIR;
const std::string kProfile = kRobots + "/unitree_g1/profile.json";

json shipped_profile() {
  std::ifstream in(kProfile);
  return json::parse(in);
}

std::string temp_path(const std::string& leaf) {
  return (std::filesystem::temp_directory_path() / ("han_robot_" + std::to_string(::getpid()) + "_" + leaf)).string();
}

// Loads `j` from a temporary file; a relative "mjcf" is made absolute to the shipped folder first.
han::Result<hv::Robot> load_variant(json j) {
  if (j.contains("mjcf") && j["mjcf"].is_string()) j["mjcf"] = kRobots + "/unitree_g1/" + j["mjcf"].get<std::string>();
  const std::string path = temp_path("profile.json");
  std::ofstream(path) << j.dump();
  auto r = hv::load_robot_profile(path);
  std::filesystem::remove(path);
  return r;
}

void expect_invalid(const han::Result<hv::Robot>& r, const std::string& field) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "robot_profile_invalid");
  EXPECT_EQ(r.error().field, field) << r.error().detail;
}

}  // namespace

TEST(RobotProfile, JointOrderIsSpec42) {
  const std::vector<std::string> leg = {"hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll"};
  const std::vector<std::string> arm = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                                        "wrist_roll",     "wrist_pitch",   "wrist_yaw"};
  std::vector<std::string> expected;
  for (const auto& j : leg) expected.push_back("left_" + j + "_joint");
  for (const auto& j : leg) expected.push_back("right_" + j + "_joint");
  for (const char* j : {"waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint"}) expected.push_back(j);
  for (const auto& j : arm) expected.push_back("left_" + j + "_joint");
  for (const auto& j : arm) expected.push_back("right_" + j + "_joint");
  auto r = hv::load_robot(kRobots, "unitree_g1");
  ASSERT_TRUE(r.ok()) << r.error().code << " " << r.error().field << " " << r.error().detail;
  EXPECT_EQ(r->profile.joints, expected);
}

TEST(RobotProfile, TorqueLimitsAreSpec42) {
  const std::vector<double> leg = {88, 139, 88, 139, 50, 50};
  const std::vector<double> arm = {25, 25, 25, 25, 25, 5, 5};
  std::vector<double> expected;
  for (int side = 0; side < 2; ++side) expected.insert(expected.end(), leg.begin(), leg.end());
  expected.insert(expected.end(), {88, 50, 50});
  for (int side = 0; side < 2; ++side) expected.insert(expected.end(), arm.begin(), arm.end());
  auto r = hv::load_robot(kRobots, "unitree_g1");
  ASSERT_TRUE(r.ok()) << r.error().detail;
  EXPECT_EQ(r->profile.torque_limits, expected);
}

TEST(RobotProfile, BindsEveryName) {
  auto r = hv::load_robot(kRobots, "unitree_g1");
  ASSERT_TRUE(r.ok()) << r.error().detail;
  const mjModel* m = r->model.get();
  ASSERT_EQ(r->joint_qpos_adr.size(), 29u);
  for (std::size_t i = 0; i < 29; ++i) {
    const int jid = mj_name2id(m, mjOBJ_JOINT, r->profile.joints[i].c_str());
    EXPECT_EQ(r->joint_qpos_adr[i], m->jnt_qposadr[jid]);
    EXPECT_EQ(r->joint_dof_adr[i], m->jnt_dofadr[jid]);
    EXPECT_EQ(m->actuator_trnid[2 * r->actuator_ids[i]], jid);
  }
  EXPECT_EQ(r->root_body_id, mj_name2id(m, mjOBJ_BODY, "pelvis"));
  EXPECT_EQ(r->tracked_body_ids.size(), r->profile.tracked_bodies.size());
  EXPECT_GE(r->tracked_body_ids.size(), 13u);
  EXPECT_EQ(r->foot_site_ids[0].size(), 4u);
  EXPECT_EQ(r->foot_site_ids[1].size(), 4u);
  EXPECT_NEAR(r->total_mass, mj_getTotalmass(m), 1e-12);
  EXPECT_GT(r->model_bytes.size(), 1000u);
  EXPECT_EQ(r->profile.nominal_pose.joints.size(), 29u);
}

TEST(RobotProfile, MissingJointNamesTheField) {
  json j = shipped_profile();
  j["joints"][3] = "no_such_joint";
  expect_invalid(load_variant(j), "joints[3]");
}

TEST(RobotProfile, TorqueLimitMismatchIsAnError) {
  json j = shipped_profile();
  j["torque_limits"][0] = 100;
  expect_invalid(load_variant(j), "torque_limits[0]");
}

TEST(RobotProfile, MissingFieldsAreNamed) {
  for (const char* key : {"name", "mjcf", "root_body", "joints", "torque_limits", "feet", "tracked_bodies",
                          "nominal_pose"}) {
    json j = shipped_profile();
    j.erase(key);
    expect_invalid(load_variant(j), key);
  }
}

TEST(RobotProfile, BadNamesAreNamed) {
  json j = shipped_profile();
  j["feet"]["right"]["sites"][2] = "nowhere";
  expect_invalid(load_variant(j), "feet.right.sites[2]");
  j = shipped_profile();
  j["feet"]["left"]["sites"][0] = "right_heel_in";  // exists, but on the other foot
  expect_invalid(load_variant(j), "feet.left.sites[0]");
  j = shipped_profile();
  j["tracked_bodies"][1] = "no_body";
  expect_invalid(load_variant(j), "tracked_bodies[1]");
  j = shipped_profile();
  j["root_body"] = "torso_link";
  expect_invalid(load_variant(j), "root_body");
  j = shipped_profile();
  j["torque_limits"].erase(0);
  expect_invalid(load_variant(j), "torque_limits");
  j = shipped_profile();
  j["nominal_pose"]["joints"].erase(0);
  expect_invalid(load_variant(j), "nominal_pose.joints");
}

TEST(RobotProfile, UnreadableFilesAreErrors) {
  auto r = hv::load_robot(kRobots, "no_such_robot");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "robot_profile_invalid");
  json j = shipped_profile();
  j["mjcf"] = "missing.xml";
  auto m = load_variant(j);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, "model_load_failed");
  EXPECT_FALSE(hv::parse_robot_profile("{not json").ok());
}

TEST(RobotProfile, BrokenMjcfIsModelLoadFailed) {
  const std::string dir = temp_path("dir");
  std::filesystem::create_directories(dir);
  json j = shipped_profile();
  j["mjcf"] = "bad.xml";
  std::ofstream(dir + "/bad.xml") << "<mujoco><worldbody><body><geom type='nonsense'/></body></worldbody></mujoco>";
  std::ofstream(dir + "/profile.json") << j.dump();
  auto r = hv::load_robot_profile(dir + "/profile.json");
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "model_load_failed");
}

namespace {

// Loads the shipped profile against a copy of the shipped MJCF with `from` replaced by `to`.
han::Result<hv::Robot> load_with_edited_mjcf(const std::string& from, const std::string& to) {
  std::ifstream in(kRobots + "/unitree_g1/g1.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  const std::string mjcf = temp_path("edited.xml");
  std::ofstream(mjcf) << xml;
  json j = shipped_profile();
  j["mjcf"] = mjcf;  // an absolute path wins over the profile folder
  const std::string path = temp_path("edited_profile.json");
  std::ofstream(path) << j.dump();
  auto r = hv::load_robot_profile(path);
  std::filesystem::remove(path);
  std::filesystem::remove(mjcf);
  return r;
}

}  // namespace

TEST(RobotProfile, ActuatorsAreCheckedPerJoint) {
  const std::string knee = R"(<motor name="left_knee_joint" joint="left_knee_joint" gear="1" ctrlrange="-139 139" forcerange="-139 139" />)";
  // A position servo is not a torque motor.
  expect_invalid(load_with_edited_mjcf(knee, R"(<position name="left_knee_joint" joint="left_knee_joint" kp="100" ctrlrange="-0.08 2.8" forcerange="-139 139" />)"),
                 "torque_limits[3]");
  // A motor whose ctrlrange allows more torque than the limit.
  expect_invalid(load_with_edited_mjcf(knee, R"(<motor name="left_knee_joint" joint="left_knee_joint" gear="2" ctrlrange="-139 139" forcerange="-139 139" />)"),
                 "torque_limits[3]");
  // No actuator, or two, on the joint.
  expect_invalid(load_with_edited_mjcf(knee, ""), "joints[3]");
  expect_invalid(load_with_edited_mjcf(knee, knee + R"(<motor name="extra" joint="left_knee_joint" ctrlrange="-1 1" forcerange="-1 1" />)"),
                 "joints[3]");
}

TEST(RobotProfile, JointsMustBeHinges) {
  expect_invalid(load_with_edited_mjcf(R"(<joint name="left_knee_joint" axis="0 1 0")",
                                       R"(<joint name="left_knee_joint" type="slide" axis="0 1 0")"),
                 "joints[3]");
}
