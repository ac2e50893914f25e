// Where a motion's numbers go in a model's qpos / qvel.
#include "resample.h"

namespace han::validator {

Result<QposLayout> qpos_layout(const mjModel* m, int root_body_id, std::span<const int> joint_ids) {
  if (root_body_id <= 0 || root_body_id >= m->nbody || m->body_jntnum[root_body_id] < 1)
    return make_error("robot_profile_invalid", "the root body has no joint", "root_body");
  const int root_jnt = m->body_jntadr[root_body_id];
  if (m->jnt_type[root_jnt] != mjJNT_FREE)
    return make_error("robot_profile_invalid", "the root body's joint is not a free joint", "root_body");
  QposLayout l;
  l.nq = m->nq;
  l.nv = m->nv;
  l.root_qpos_adr = m->jnt_qposadr[root_jnt];
  l.root_dof_adr = m->jnt_dofadr[root_jnt];
  for (std::size_t k = 0; k < joint_ids.size(); ++k) {
    const int j = joint_ids[k];
    if (j < 0 || j >= m->njnt || (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE))
      return make_error("robot_profile_invalid", "not a hinge or slide joint", "joints[" + std::to_string(k) + "]");
    l.joint_qpos_adr.push_back(m->jnt_qposadr[j]);
    l.joint_dof_adr.push_back(m->jnt_dofadr[j]);
    l.joint_ids.push_back(j);
  }
  l.qpos0.assign(m->qpos0, m->qpos0 + m->nq);
  return l;
}

Result<QposLayout> qpos_layout(const Robot& robot) {
  const mjModel* m = robot.model.get();
  std::vector<int> joint_ids;
  for (int adr : robot.joint_qpos_adr) {
    int found = -1;
    for (int j = 0; j < m->njnt && found < 0; ++j)
      if (m->jnt_qposadr[j] == adr && m->jnt_type[j] != mjJNT_FREE) found = j;
    joint_ids.push_back(found);
  }
  return qpos_layout(m, robot.root_body_id, joint_ids);
}

}  // namespace han::validator
