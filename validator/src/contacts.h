// Foot contact points: where on the feet the floor can push, grouped as the four SPEC §4.1 contact flags
// [left heel, left toe, right heel, right toe].
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"
#include "han/validator/robot.h"

namespace han::validator {

/// Index of each contact flag / group.
enum ContactGroup : int { kLeftHeel = 0, kLeftToe = 1, kRightHeel = 2, kRightToe = 3 };
inline constexpr int kContactGroups = 4;
/// Group of a support point on a body other than the feet (knees, hands, pelvis… on the floor).
inline constexpr int kBodySupport = 4;

/// A point fixed on a body: world position = xpos[body] + xmat[body]·local; the sole is `radius` below it
/// (a contact sphere's centre and radius; 0 for a bare point).
struct ContactPoint {
  int body = -1;
  std::array<double, 3> local{};
  double radius = 0;
  int group = kLeftHeel;
};

struct ContactLayout {
  std::vector<ContactPoint> points;
  std::array<std::vector<int>, kContactGroups> group_points;  ///< indices into `points` per group
};

/// The robot profile's foot sites: per foot, the first half of its sites heel, the second half toe
/// (SPEC profile convention), sole clearance = site z − site_radius.
/// Fails with `robot_profile_invalid` when a foot has no sites or an odd number.
Result<ContactLayout> contact_layout(const Robot& robot);

/// Builds a layout from explicit points (group set in each); fills group_points.
ContactLayout contact_layout_from_points(std::vector<ContactPoint> points);

/// World position of a contact point's sole (centre minus radius along world z). Needs xpos/xmat.
std::array<double, 3> contact_world_sole(const mjData* d, const ContactPoint& p);

/// Support points from the other bodies: for every collision geom (contype or conaffinity set) of a body
/// not in `excluded` (the feet, the world), its lowest point in the world (sphere, capsule, box and
/// cylinder exactly; other shapes are skipped) when that lies below `max_height` — where a kneeling,
/// sitting or lying reference rests on the floor. Appended to `out` as body-fixed points (group
/// kBodySupport, radius 0). Needs geom_xpos/geom_xmat and xpos/xmat (mj_kinematics). Does not allocate
/// beyond `out`'s growth.
void body_support_points(const mjModel* m, const mjData* d, const std::vector<std::uint8_t>& excluded,
                         double max_height, std::vector<ContactPoint>& out);

}  // namespace han::validator
