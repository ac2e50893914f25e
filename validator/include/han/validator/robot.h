// A robot for the gate: its MJCF (loaded once, shared read-only) and its profile (joint order, feet,
// tracked bodies, torque limits), read from robots/<name>/profile.json.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>


#include "han/eip712/bytes.h"
#include "han/eip712/result.h"
#include "han/validator/mujoco_types.h"

namespace han::validator {

/// The loaded MJCF: read-only after loading, shared by all workers (validator/src/mujoco_env.h loads it).
using ModelPtr = std::shared_ptr<const mjModel>;

/// A foot: the body it belongs to and its contact points in the order [heel…, toe…] as MJCF site names.
struct FootProfile {
  std::string body;                  ///< e.g. "left_ankle_roll_link"
  std::vector<std::string> sites;    ///< contact-point sites; the first half heel, the second half toe
  double site_radius = 0;            ///< radius of the contact sphere at each site: sole clearance = site z − this
};

/// A standing pose the robot holds with a joint PD (feet flat, contact spheres touching the floor).
/// Motion generators start from it.
struct NominalPose {
  std::array<double, 3> root_pos{};
  std::array<double, 4> root_quat_wxyz{1, 0, 0, 0};
  std::vector<double> joints;        ///< rad, profile joint order
};

/// Robot profile as data (robots/<name>/profile.json), so another MJCF can be configured.
struct RobotProfile {
  std::string name;                       ///< e.g. "unitree_g1"
  std::string mjcf;                       ///< MJCF path, relative to the profile file's folder
  std::string root_body;                  ///< floating-base body, e.g. "pelvis"
  std::vector<std::string> joints;        ///< actuated joints in motion order (SPEC §4.2)
  std::vector<double> torque_limits;      ///< N·m, same order as `joints`
  std::array<FootProfile, 2> feet;        ///< left, right
  std::vector<std::string> tracked_bodies;  ///< bodies whose positions MPJPE compares
  NominalPose nominal_pose;               ///< "nominal_pose" in profile.json
};

/// A loaded robot: profile, model, and the index maps the gate needs. Immutable and thread-safe.
struct Robot {
  RobotProfile profile;
  ModelPtr model;
  Bytes model_bytes;                 ///< the MJCF file's bytes (part of validatorId)
  Bytes profile_bytes;               ///< the profile file's bytes (part of validatorId); empty if bound in memory
  std::vector<int> joint_qpos_adr;   ///< qpos address per profile joint
  std::vector<int> joint_dof_adr;    ///< qvel/dof address per profile joint
  std::vector<int> actuator_ids;     ///< actuator driving each profile joint
  std::vector<int> tracked_body_ids;
  int root_body_id = -1;
  double total_mass = 0;
  std::array<int, 2> foot_body_ids{-1, -1};            ///< left, right
  std::array<std::vector<int>, 2> foot_site_ids;       ///< per foot, in the profile's site order
  std::string mjcf_path;                               ///< resolved path of the loaded MJCF
};

/// Reads robots/<name>/profile.json under `robots_dir`, loads the MJCF, resolves every name.
/// Fails with `robot_profile_invalid` / `model_load_failed` naming the field or file.
Result<Robot> load_robot(const std::string& robots_dir, const std::string& name);

/// Loads from an explicit profile file.
Result<Robot> load_robot_profile(const std::string& profile_path);

/// Parses a profile document without loading its MJCF (every field present and well-typed).
/// `robot_profile_invalid` naming the field otherwise.
Result<RobotProfile> parse_robot_profile(const std::string& json_text);

/// Resolves every profile name against `model` and checks it (hinge joints, one torque motor per joint
/// whose limits equal `torque_limits`, sites on their foot bodies, a free-floating root).
/// `mjcf_bytes` is stored as `model_bytes`.
Result<Robot> bind_robot(RobotProfile profile, ModelPtr model, Bytes mjcf_bytes);

}  // namespace han::validator
