#include "zoo_build.h"

#include <cmath>
#include <string>

#include "han/validator/zoo.h"

namespace han::validator::zoo {
namespace {

MotionFrame record(const ZooBody& body, const std::vector<double>& q, const std::array<bool, 4>& contacts) {
  const mjModel* m = body.robot->model.get();
  const int adr = m->jnt_qposadr[m->body_jntadr[body.robot->root_body_id]];
  MotionFrame f;
  f.root_pos = {q[adr], q[adr + 1], q[adr + 2]};
  f.root_quat_wxyz = {q[adr + 3], q[adr + 4], q[adr + 5], q[adr + 6]};
  for (int a : body.robot->joint_qpos_adr) f.joints.push_back(q[a]);
  std::array<std::uint8_t, 4> flags{};
  for (int k = 0; k < 4; ++k) flags[k] = contacts[k] ? 1 : 0;
  f.contacts = flags;
  return f;
}

}  // namespace

Result<Motion> solve_timeline(const ZooBody& body, double duration_s, const Timeline& timeline) {
  const auto frames = static_cast<int>(std::lround(duration_s * kZooFps));
  Motion motion;
  motion.fps = kZooFps;
  motion.joint_count = static_cast<int>(body.robot->profile.joints.size());
  WholeBodyIk ik(body);
  std::vector<double> q;
  for (int i = 0; i <= frames; ++i) {
    const FrameTargets t = timeline(static_cast<double>(i) / kZooFps);
    if (i == 0) q = initial_qpos(body, t.pose);
    try {
      const Status s = ik.solve(t.pose, q);
      if (!s) return make_error(s.error().code, s.error().detail, "frames[" + std::to_string(i) + "]");
    } catch (const MujocoError& e) {
      return make_error("zoo_ik_failed", e.what(), "frames[" + std::to_string(i) + "]");
    }
    motion.frames.push_back(record(body, q, t.contacts));
  }
  return motion;
}

FrameTargets standing_targets(const ZooBody& body, double root_z) {
  FrameTargets t;
  for (int f = 0; f < 2; ++f) {
    t.pose.foot_pos[f] = body.foot_origin(f, body.stance[f]);
    t.pose.foot_rot[f] = body.foot_orientation(f, body.stance[f].yaw);
  }
  t.pose.com_xy = 0.5 * (body.support_centre(0, body.stance[0]) + body.support_centre(1, body.stance[1]));
  t.pose.root_z = root_z;
  t.pose.joints = body.nominal_joints;
  return t;
}

FrameTargets gait_targets(const ZooBody& body, const GaitSample& g, const Eigen::Vector2d& com_xy, double root_z) {
  FrameTargets t = standing_targets(body, root_z);
  for (int f = 0; f < 2; ++f) {
    const FootPose pose = body.foot_pose(f, g.feet[f], g.lift[f], g.pitch[f]);
    t.pose.foot_pos[f] = pose.pos;
    t.pose.foot_rot[f] = pose.rot;
    t.contacts[2 * f] = g.heel[f];
    t.contacts[2 * f + 1] = g.toe[f];
  }
  t.pose.com_xy = com_xy;
  const double yaw = 0.5 * (g.feet[0].yaw + g.feet[1].yaw);
  t.pose.root_rot = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

Result<double> standing_com_height(const ZooBody& body, double root_z) {
  const FrameTargets t = standing_targets(body, root_z);
  WholeBodyIk ik(body);
  std::vector<double> q = initial_qpos(body, t.pose);
  try {
    const Status s = ik.solve(t.pose, q);
    if (!s) return s.error();
    return ik.com(q).z();
  } catch (const MujocoError& e) {
    return make_error("zoo_ik_failed", e.what());
  }
}

Result<int> require_joint(const ZooBody& body, const std::string& name) {
  const auto j = body.joint(name);
  if (!j) return make_error("zoo_robot_unsupported", "the zoo needs joint " + name, "joints");
  return *j;
}

}  // namespace han::validator::zoo
