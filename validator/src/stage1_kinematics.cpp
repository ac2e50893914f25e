// Stage 1: world positions per raw frame (one mj_kinematics per frame).
#include <algorithm>
#include <limits>

#include "stage1_internal.h"

namespace han::validator::stage1 {

FrameKinematics frame_kinematics(const mjModel* m, mjData* d, const QposLayout& layout, const Motion& motion,
                                 const ContactLayout& contacts) {
  FrameKinematics k;
  k.frames = static_cast<int>(motion.frames.size());
  k.points = static_cast<int>(contacts.points.size());
  k.sole.resize(static_cast<std::size_t>(k.frames) * k.points * 3);
  k.min_body_z.resize(static_cast<std::size_t>(k.frames));
  k.min_body.resize(static_cast<std::size_t>(k.frames));
  k.root_height.resize(static_cast<std::size_t>(k.frames));
  std::copy(layout.qpos0.begin(), layout.qpos0.end(), d->qpos);
  for (int f = 0; f < k.frames; ++f) {
    const MotionFrame& fr = motion.frames[static_cast<std::size_t>(f)];
    std::copy(fr.root_pos.begin(), fr.root_pos.end(), d->qpos + layout.root_qpos_adr);
    std::copy(fr.root_quat_wxyz.begin(), fr.root_quat_wxyz.end(), d->qpos + layout.root_qpos_adr + 3);
    for (std::size_t j = 0; j < layout.joint_qpos_adr.size(); ++j) d->qpos[layout.joint_qpos_adr[j]] = fr.joints[j];
    mj_kinematics(m, d);
    for (int p = 0; p < k.points; ++p) {
      const auto s = contact_world_sole(d, contacts.points[static_cast<std::size_t>(p)]);
      std::copy(s.begin(), s.end(), k.sole.data() + (static_cast<std::size_t>(f) * k.points + p) * 3);
    }
    double lo = std::numeric_limits<double>::infinity();
    int lo_body = 0;
    for (int b = 1; b < m->nbody; ++b)
      if (d->xpos[3 * b + 2] < lo) lo = d->xpos[3 * b + 2], lo_body = b;
    k.min_body_z[static_cast<std::size_t>(f)] = lo;
    k.min_body[static_cast<std::size_t>(f)] = lo_body;
    k.root_height[static_cast<std::size_t>(f)] = fr.root_pos[2];
  }
  return k;
}

}  // namespace han::validator::stage1
