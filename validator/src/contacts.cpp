// Foot contact points from the robot profile's sites.
#include "contacts.h"

namespace han::validator {

Result<ContactLayout> contact_layout(const Robot& robot) {
  const mjModel* m = robot.model.get();
  std::vector<ContactPoint> points;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<int>& sites = robot.foot_site_ids[static_cast<std::size_t>(foot)];
    const std::string field = std::string("feet.") + (foot == 0 ? "left" : "right") + ".sites";
    if (sites.empty() || sites.size() % 2 != 0)
      return make_error("robot_profile_invalid", "a foot needs an even, non-zero number of contact sites", field);
    for (std::size_t k = 0; k < sites.size(); ++k) {
      const int s = sites[k];
      if (s < 0 || s >= m->nsite) return make_error("robot_profile_invalid", "unresolved contact site", field);
      ContactPoint p;
      p.body = m->site_bodyid[s];
      p.local = {m->site_pos[3 * s], m->site_pos[3 * s + 1], m->site_pos[3 * s + 2]};
      p.radius = robot.profile.feet[static_cast<std::size_t>(foot)].site_radius;
      const bool toe = k >= sites.size() / 2;
      p.group = foot == 0 ? (toe ? kLeftToe : kLeftHeel) : (toe ? kRightToe : kRightHeel);
      points.push_back(p);
    }
  }
  return contact_layout_from_points(std::move(points));
}

ContactLayout contact_layout_from_points(std::vector<ContactPoint> points) {
  ContactLayout l;
  l.points = std::move(points);
  for (std::size_t i = 0; i < l.points.size(); ++i)
    l.group_points[static_cast<std::size_t>(l.points[i].group)].push_back(static_cast<int>(i));
  return l;
}

std::array<double, 3> contact_world_sole(const mjData* d, const ContactPoint& p) {
  const double* x = d->xpos + 3 * p.body;
  const double* r = d->xmat + 9 * p.body;
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i)
    w[static_cast<std::size_t>(i)] = x[i] + r[3 * i] * p.local[0] + r[3 * i + 1] * p.local[1] + r[3 * i + 2] * p.local[2];
  w[2] -= p.radius;
  return w;
}

}  // namespace han::validator
