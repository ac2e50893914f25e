// What the zoo's planners need to know about a robot: its feet (contact points, sole height, the flat
// orientation), the leg joints the whole-body IK moves, the nominal standing pose, and joints by name.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "han/eip712/result.h"
#include "han/validator/robot.h"

namespace han::validator::zoo {

/// A foot on the floor: the foot body origin's horizontal position and its heading (rad).
struct FootPlacement {
  double x = 0, y = 0, yaw = 0;
};

struct FootGeometry {
  int body = -1;
  std::vector<Eigen::Vector3d> points;  ///< contact-sphere centres, foot frame; first half heel, second toe
  double radius = 0;                    ///< contact-sphere radius
  Eigen::Quaterniond flat;              ///< foot-body orientation, in world, when the sole is flat (yaw 0)
  double sole_height = 0;               ///< foot-origin height at which the flat sole touches z = 0
  Eigen::Vector2d centre;               ///< support-area centre in the foot frame (horizontal)
  Eigen::Vector3d toe_pivot;            ///< mean of the toe contact centres, foot frame
};

/// A foot-body pose in the world.
struct FootPose {
  Eigen::Vector3d pos;
  Eigen::Quaterniond rot;
};

struct ZooBody {
  const Robot* robot = nullptr;
  std::array<FootGeometry, 2> feet;     ///< left, right
  std::vector<int> ik_dofs;             ///< root dofs then every joint dof on a root→foot chain
  std::vector<double> nominal_joints;   ///< profile order
  double stand_height = 0;              ///< root height of the nominal pose
  std::array<FootPlacement, 2> stance;  ///< nominal foot placements with the root above the origin

  /// Index of a profile joint, or nullopt.
  std::optional<int> joint(const std::string& name) const;
  /// Foot-body origin (world) for a placement lifted `lift` above the floor.
  Eigen::Vector3d foot_origin(int foot, const FootPlacement& p, double lift = 0) const;
  /// Flat foot-body orientation with heading `yaw`.
  Eigen::Quaterniond foot_orientation(int foot, double yaw) const;
  /// Pose of a foot placed at `p`, lifted by `lift` and pitched heel-up by `pitch` about its toe contacts
  /// (which stay where they are on the flat foot).
  FootPose foot_pose(int foot, const FootPlacement& p, double lift, double pitch) const;
  /// Support-area centre of a placed foot (world, horizontal).
  Eigen::Vector2d support_centre(int foot, const FootPlacement& p) const;
};

/// Reads the geometry from the robot's model and profile. `zoo_robot_unsupported` if the feet have no
/// contact sites or the nominal pose does not match the joint list.
Result<ZooBody> make_zoo_body(const Robot& robot);

}  // namespace han::validator::zoo
