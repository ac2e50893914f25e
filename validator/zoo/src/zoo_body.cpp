#include "zoo_body.h"

#include <algorithm>

#include "mujoco_env.h"

namespace han::validator::zoo {
namespace {

Eigen::Vector3d vec3(const mjtNum* p) { return {p[0], p[1], p[2]}; }
Eigen::Quaterniond quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }

// Sets the nominal pose with the root at the origin (height `z`) and runs forward kinematics.
void pose_nominal(const ZooBody& b, mjData* d, double z) {
  const mjModel* m = b.robot->model.get();
  mju_copy(d->qpos, m->qpos0, m->nq);
  const int root_adr = m->jnt_qposadr[m->body_jntadr[b.robot->root_body_id]];
  d->qpos[root_adr + 0] = 0;
  d->qpos[root_adr + 1] = 0;
  d->qpos[root_adr + 2] = z;
  d->qpos[root_adr + 3] = 1;
  d->qpos[root_adr + 4] = d->qpos[root_adr + 5] = d->qpos[root_adr + 6] = 0;
  for (std::size_t j = 0; j < b.nominal_joints.size(); ++j) {
    d->qpos[b.robot->joint_qpos_adr[j]] = b.nominal_joints[j];
  }
  mj_kinematics(m, d);
}

// Dofs of the joints between the root and `body` (exclusive of the root's own free joint).
void add_chain_dofs(const mjModel* m, int root, int body, std::vector<int>& dofs) {
  for (int b = body; b != root && b > 0; b = m->body_parentid[b]) {
    for (int j = 0; j < m->body_jntnum[b]; ++j) {
      const int jnt = m->body_jntadr[b] + j;
      if (std::find(dofs.begin(), dofs.end(), m->jnt_dofadr[jnt]) == dofs.end()) dofs.push_back(m->jnt_dofadr[jnt]);
    }
  }
}

Result<FootGeometry> read_foot(const Robot& robot, int foot, const mjData* d) {
  const mjModel* m = robot.model.get();
  FootGeometry g;
  g.body = robot.foot_body_ids[foot];
  g.radius = robot.profile.feet[foot].site_radius;
  if (g.body < 0 || robot.foot_site_ids[foot].size() < 2) {
    return make_error("zoo_robot_unsupported", "a foot needs a body and heel and toe contact sites",
                      "feet." + std::string(foot == 0 ? "left" : "right"));
  }
  g.flat = quat(d->xquat + 4 * g.body);
  double lowest = 0;
  g.centre.setZero();
  for (int s : robot.foot_site_ids[foot]) {
    const Eigen::Vector3d p = vec3(m->site_pos + 3 * s);
    g.points.push_back(p);
    lowest = std::min(lowest, (g.flat * p).z());
    g.centre += p.head<2>();
  }
  g.centre /= static_cast<double>(g.points.size());
  g.toe_pivot.setZero();
  const std::size_t half = g.points.size() / 2;
  for (std::size_t i = half; i < g.points.size(); ++i) g.toe_pivot += g.points[i];
  g.toe_pivot /= static_cast<double>(g.points.size() - half);
  g.sole_height = g.radius - lowest;
  return g;
}

}  // namespace

std::optional<int> ZooBody::joint(const std::string& name) const {
  const auto& joints = robot->profile.joints;
  const auto it = std::find(joints.begin(), joints.end(), name);
  if (it == joints.end()) return std::nullopt;
  return static_cast<int>(it - joints.begin());
}

Eigen::Vector3d ZooBody::foot_origin(int foot, const FootPlacement& p, double lift) const {
  return {p.x, p.y, feet[foot].sole_height + lift};
}

Eigen::Quaterniond ZooBody::foot_orientation(int foot, double yaw) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * feet[foot].flat;
}

FootPose ZooBody::foot_pose(int foot, const FootPlacement& p, double lift, double pitch) const {
  const Eigen::Quaterniond flat = foot_orientation(foot, p.yaw);
  const Eigen::Vector3d pivot = foot_origin(foot, p, lift) + flat * feet[foot].toe_pivot;
  // Pitch about the foot's own lateral axis, heel up for positive angles.
  const Eigen::Vector3d lateral = flat * (feet[foot].flat.conjugate() * Eigen::Vector3d::UnitY());
  const Eigen::Quaterniond rot = Eigen::Quaterniond(Eigen::AngleAxisd(pitch, lateral)) * flat;
  return {pivot - rot * feet[foot].toe_pivot, rot};
}

Eigen::Vector2d ZooBody::support_centre(int foot, const FootPlacement& p) const {
  const Eigen::Vector3d c(feet[foot].centre.x(), feet[foot].centre.y(), 0);
  return Eigen::Vector2d(p.x, p.y) + (foot_orientation(foot, p.yaw) * c).head<2>();
}

Result<ZooBody> make_zoo_body(const Robot& robot) {
  const mjModel* m = robot.model.get();
  ZooBody b;
  b.robot = &robot;
  const auto& nominal = robot.profile.nominal_pose;
  if (nominal.joints.size() != robot.profile.joints.size() || nominal.root_pos[2] <= 0) {
    return make_error("zoo_robot_unsupported", "the profile's nominal pose does not match its joints",
                      "nominal_pose");
  }
  b.nominal_joints = nominal.joints;
  b.stand_height = nominal.root_pos[2];
  install_mujoco_handlers();
  DataPtr d = make_data(m);
  pose_nominal(b, d.get(), b.stand_height);
  const int root_dof = m->jnt_dofadr[m->body_jntadr[robot.root_body_id]];
  for (int i = 0; i < 6; ++i) b.ik_dofs.push_back(root_dof + i);
  for (int f = 0; f < 2; ++f) {
    auto g = read_foot(robot, f, d.get());
    if (!g) return g.error();
    b.feet[f] = std::move(g.value());
    const Eigen::Vector3d o = vec3(d->xpos + 3 * b.feet[f].body);
    b.stance[f] = FootPlacement{o.x(), o.y(), 0};
    add_chain_dofs(m, robot.root_body_id, b.feet[f].body, b.ik_dofs);
  }
  std::sort(b.ik_dofs.begin() + 6, b.ik_dofs.end());
  return b;
}

}  // namespace han::validator::zoo
