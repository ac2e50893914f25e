// Loading a robot: profile.json + its MJCF, every profile name resolved and checked against the model.
#include "han/validator/robot.h"
#include "mujoco_env.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

namespace han::validator {
namespace {

Error invalid(const std::string& field, const std::string& detail) {
  return make_error("robot_profile_invalid", detail, field);
}

std::string indexed(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

std::optional<Bytes> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int name_id(const mjModel* m, mjtObj type, const std::string& name) { return mj_name2id(m, type, name.c_str()); }

// The one actuator that drives joint `jid`; -1 when there is none, -2 when there are several.
int actuator_for_joint(const mjModel* m, int jid) {
  int found = -1;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != jid) continue;
    if (found >= 0) return -2;
    found = a;
  }
  return found;
}

bool symmetric(const mjtNum* range, double limit) {
  constexpr double kTol = 1e-9;
  return std::abs(range[0] + limit) <= kTol && std::abs(range[1] - limit) <= kTol;
}

// A torque motor: force = gear · ctrl, clamped to ±limit by forcerange and/or ctrlrange.
std::optional<Error> check_motor(const mjModel* m, int a, double limit, const std::string& field) {
  if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
      m->actuator_biastype[a] != mjBIAS_NONE) {
    return invalid(field, "actuator is not a torque motor");
  }
  const double scale = m->actuator_gear[6 * a] * m->actuator_gainprm[mjNGAIN * a];
  const bool flim = m->actuator_forcelimited[a] != 0;
  const bool clim = m->actuator_ctrllimited[a] != 0;
  if (!flim && !clim) return invalid(field, "actuator has neither forcerange nor ctrlrange");
  if (flim && !symmetric(m->actuator_forcerange + 2 * a, limit)) {
    return invalid(field, "actuator forcerange differs from the torque limit");
  }
  const mjtNum ctrl_torque[2] = {m->actuator_ctrlrange[2 * a] * scale, m->actuator_ctrlrange[2 * a + 1] * scale};
  if (clim && !symmetric(ctrl_torque, limit)) return invalid(field, "actuator ctrlrange differs from the torque limit");
  return std::nullopt;
}

std::optional<Error> bind_joints(const mjModel* m, Robot& r) {
  const auto& p = r.profile;
  for (std::size_t i = 0; i < p.joints.size(); ++i) {
    const int jid = name_id(m, mjOBJ_JOINT, p.joints[i]);
    if (jid < 0) return invalid(indexed("joints", i), "no joint '" + p.joints[i] + "' in the MJCF");
    if (m->jnt_type[jid] != mjJNT_HINGE) return invalid(indexed("joints", i), "joint is not a hinge");
    const int a = actuator_for_joint(m, jid);
    if (a < 0) {
      return invalid(indexed("joints", i), a == -1 ? "no actuator drives the joint" : "several actuators drive the joint");
    }
    if (auto e = check_motor(m, a, p.torque_limits[i], indexed("torque_limits", i))) return e;
    r.joint_qpos_adr.push_back(m->jnt_qposadr[jid]);
    r.joint_dof_adr.push_back(m->jnt_dofadr[jid]);
    r.actuator_ids.push_back(a);
  }
  return std::nullopt;
}

std::optional<Error> bind_root(const mjModel* m, Robot& r) {
  r.root_body_id = name_id(m, mjOBJ_BODY, r.profile.root_body);
  if (r.root_body_id < 0) return invalid("root_body", "no body '" + r.profile.root_body + "' in the MJCF");
  const int j = m->body_jntadr[r.root_body_id];
  if (m->body_jntnum[r.root_body_id] != 1 || m->jnt_type[j] != mjJNT_FREE || m->jnt_qposadr[j] != 0) {
    return invalid("root_body", "root body must carry the model's first joint, a free joint");
  }
  return std::nullopt;
}

std::optional<Error> bind_feet(const mjModel* m, Robot& r) {
  for (std::size_t f = 0; f < 2; ++f) {
    const FootProfile& foot = r.profile.feet[f];
    const std::string field = std::string("feet.") + (f == 0 ? "left" : "right");
    r.foot_body_ids[f] = name_id(m, mjOBJ_BODY, foot.body);
    if (r.foot_body_ids[f] < 0) return invalid(field + ".body", "no body '" + foot.body + "' in the MJCF");
    for (std::size_t s = 0; s < foot.sites.size(); ++s) {
      const int sid = name_id(m, mjOBJ_SITE, foot.sites[s]);
      if (sid < 0) return invalid(indexed(field + ".sites", s), "no site '" + foot.sites[s] + "' in the MJCF");
      if (m->site_bodyid[sid] != r.foot_body_ids[f]) {
        return invalid(indexed(field + ".sites", s), "site is not on the foot body");
      }
      r.foot_site_ids[f].push_back(sid);
    }
  }
  return std::nullopt;
}

std::optional<Error> bind_tracked(const mjModel* m, Robot& r) {
  const auto& names = r.profile.tracked_bodies;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int b = name_id(m, mjOBJ_BODY, names[i]);
    if (b < 0) return invalid(indexed("tracked_bodies", i), "no body '" + names[i] + "' in the MJCF");
    r.tracked_body_ids.push_back(b);
  }
  return std::nullopt;
}

}  // namespace

Result<Robot> bind_robot(RobotProfile profile, ModelPtr model, Bytes mjcf_bytes) {
  Robot r;
  r.profile = std::move(profile);
  r.model = std::move(model);
  r.model_bytes = std::move(mjcf_bytes);
  const mjModel* m = r.model.get();
  if (auto e = bind_root(m, r)) return *e;
  if (auto e = bind_joints(m, r)) return *e;
  if (auto e = bind_feet(m, r)) return *e;
  if (auto e = bind_tracked(m, r)) return *e;
  r.total_mass = mass_of(m);
  return r;
}

Result<Robot> load_robot_profile(const std::string& profile_path) {
  const auto text = read_file(profile_path);
  if (!text) return invalid("profile", "cannot read the profile file " + profile_path);
  auto profile = parse_robot_profile(std::string(text->begin(), text->end()));
  if (!profile) return profile.error();
  const std::filesystem::path mjcf = std::filesystem::path(profile_path).parent_path() / profile->mjcf;
  auto bytes = read_file(mjcf.string());
  if (!bytes) return make_error("model_load_failed", "cannot read the MJCF file", mjcf.string());
  auto model = load_mjcf(mjcf.string());
  if (!model) return model.error();
  auto robot = bind_robot(std::move(*profile), std::move(*model), std::move(*bytes));
  if (robot) {
    robot->mjcf_path = mjcf.string();
    robot->profile_bytes = std::move(*text);
  }
  return robot;
}

Result<Robot> load_robot(const std::string& robots_dir, const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos) {
    return invalid("name", "robot name must be a plain folder name");
  }
  return load_robot_profile((std::filesystem::path(robots_dir) / name / "profile.json").string());
}

}  // namespace han::validator
