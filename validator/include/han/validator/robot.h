// A robot for the gate: its MJCF (loaded once, shared read-only) and its profile (joint order, feet,
// tracked bodies, torque limits), read from robots/<name>/profile.json.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/validator/mujoco_env.h"

namespace han::validator {

/// A foot: the body it belongs to and its contact points in the order [heel…, toe…] as MJCF site names.
struct FootProfile {
  std::string body;                  ///< e.g. "left_ankle_roll_link"
  std::vector<std::string> sites;    ///< contact-point sites; the first half heel, the second half toe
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
};

/// A loaded robot: profile, model, and the index maps the gate needs. Immutable and thread-safe.
struct Robot {
  RobotProfile profile;
  ModelPtr model;
  Bytes model_bytes;                 ///< the MJCF file's bytes (part of validatorId)
  std::vector<int> joint_qpos_adr;   ///< qpos address per profile joint
  std::vector<int> joint_dof_adr;    ///< qvel/dof address per profile joint
  std::vector<int> actuator_ids;     ///< actuator driving each profile joint
  std::vector<int> tracked_body_ids;
  int root_body_id = -1;
  double total_mass = 0;
};

/// Reads robots/<name>/profile.json under `robots_dir`, loads the MJCF, resolves every name.
/// Fails with `robot_profile_invalid` / `model_load_failed` naming the field or file.
Result<Robot> load_robot(const std::string& robots_dir, const std::string& name);

/// Loads from an explicit profile file.
Result<Robot> load_robot_profile(const std::string& profile_path);

}  // namespace han::validator
