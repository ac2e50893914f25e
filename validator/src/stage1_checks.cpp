// Stage 1 hard kinematic checks on the raw frames (SPEC §5.1): joint limits, joint and root speed and
// acceleration, floor penetration, upside-down root, non-finite numbers.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stage1_internal.h"

namespace han::validator::stage1 {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string fmt1(const char* f, double a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::string joint_name(const mjModel* m, int jnt) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, jnt);
  return n ? n : "joint " + std::to_string(jnt);
}

double quat_angle(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace

void ViolationLog::add(const std::string& code, int key, int frame, double value, double limit,
                       const std::string& detail) {
  auto [it, fresh] = first_.try_emplace({code, key});
  KinematicViolation& v = it->second;
  if (fresh) {
    v.code = code;
    v.frame = frame;
    v.count = 1;
    v.value = value;
    v.limit = limit;
    v.detail = detail;
    return;
  }
  ++v.count;
  if (std::isnan(v.value)) return;
  if (std::isnan(value) || std::abs(value - limit) > std::abs(v.value - v.limit)) v.value = value;
}

std::vector<KinematicViolation> ViolationLog::sorted(int max_listed) const {
  std::vector<KinematicViolation> v;
  for (const auto& [key, viol] : first_) v.push_back(viol);
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  if (max_listed > 0 && v.size() > static_cast<std::size_t>(max_listed)) v.resize(static_cast<std::size_t>(max_listed));
  return v;
}

void check_joints(const mjModel* m, const QposLayout& layout, const Motion& motion, const Stage1Config& c,
                  ViolationLog& log) {
  const double fps = motion.fps;
  const auto& fr = motion.frames;
  for (std::size_t j = 0; j < layout.joint_ids.size(); ++j) {
    const int jnt = layout.joint_ids[j];
    const bool limited = m->jnt_limited[jnt] != 0;
    const double lo = m->jnt_range[2 * jnt] - c.joint_limit_tolerance_rad;
    const double hi = m->jnt_range[2 * jnt + 1] + c.joint_limit_tolerance_rad;
    for (std::size_t i = 0; i < fr.size(); ++i) {
      const double q = fr[i].joints[j];
      if (!std::isfinite(q)) log.add("non_finite", static_cast<int>(j), static_cast<int>(i), q, 0, joint_name(m, jnt));
      if (limited && (q < lo || q > hi))
        log.add("joint_limit", static_cast<int>(j), static_cast<int>(i), q, q < lo ? lo : hi,
                joint_name(m, jnt) + fmt(" %.4f rad outside the range ±tolerance (%.4f", q, q < lo ? lo : hi) + ")");
      if (i > 0) {
        const double v = std::abs(q - fr[i - 1].joints[j]) * fps;
        if (v > c.max_joint_speed_rad_s)
          log.add("joint_speed", static_cast<int>(j), static_cast<int>(i), v, c.max_joint_speed_rad_s,
                  joint_name(m, jnt) + fmt(" %.1f rad/s > %.1f", v, c.max_joint_speed_rad_s));
      }
      if (i > 0 && i + 1 < fr.size()) {
        const double a = std::abs(fr[i + 1].joints[j] - 2 * q + fr[i - 1].joints[j]) * fps * fps;
        if (a > c.max_joint_acc_rad_s2)
          log.add("joint_acc", static_cast<int>(j), static_cast<int>(i), a, c.max_joint_acc_rad_s2,
                  joint_name(m, jnt) + fmt(" %.0f rad/s² > %.0f", a, c.max_joint_acc_rad_s2));
      }
    }
  }
}

void check_root(const Motion& motion, const Stage1Config& c, ViolationLog& log) {
  const double fps = motion.fps;
  const auto& fr = motion.frames;
  const double min_up = std::cos(c.max_root_tilt_deg * M_PI / 180.0);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const auto& q = fr[i].root_quat_wxyz;
    bool finite = true;
    for (double v : fr[i].root_pos) finite = finite && std::isfinite(v);
    for (double v : q) finite = finite && std::isfinite(v);
    if (!finite) log.add("non_finite", -1, static_cast<int>(i), NAN, 0, "root position or orientation");
    const double up = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);  // world z of the root's z axis
    if (up < min_up)
      log.add("upside_down", 0, static_cast<int>(i), std::acos(std::clamp(up, -1.0, 1.0)) * 180 / M_PI, c.max_root_tilt_deg,
              fmt("root tilted %.0f° from upright (max %.0f°)", std::acos(std::clamp(up, -1.0, 1.0)) * 180 / M_PI,
                  c.max_root_tilt_deg));
    if (i == 0) continue;
    const auto& p = fr[i].root_pos;
    const auto& p0 = fr[i - 1].root_pos;
    const double v = std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]) * fps;
    if (v > c.max_root_speed_m_s)
      log.add("root_speed", 0, static_cast<int>(i), v, c.max_root_speed_m_s, fmt("root moves %.2f m/s > %.2f", v, c.max_root_speed_m_s));
    const double w = quat_angle(fr[i - 1].root_quat_wxyz, q) * fps;
    if (w > c.max_root_angular_speed_rad_s)
      log.add("root_angular_speed", 0, static_cast<int>(i), w, c.max_root_angular_speed_rad_s,
              fmt("root turns %.1f rad/s > %.1f", w, c.max_root_angular_speed_rad_s));
    if (i + 1 < fr.size()) {
      const auto& p1 = fr[i + 1].root_pos;
      const double a = std::hypot(p1[0] - 2 * p[0] + p0[0], p1[1] - 2 * p[1] + p0[1], p1[2] - 2 * p[2] + p0[2]) * fps * fps;
      if (a > c.max_root_acc_m_s2)
        log.add("root_acc", 0, static_cast<int>(i), a, c.max_root_acc_m_s2, fmt("root accelerates %.1f m/s² > %.1f", a, c.max_root_acc_m_s2));
    }
  }
}

void check_floor(const mjModel* m, const FrameKinematics& k, const ContactLayout& contacts, const Stage1Config& c,
                 ViolationLog& log) {
  const double tol = c.floor_penetration_tolerance_m;
  for (int f = 0; f < k.frames; ++f) {
    for (int p = 0; p < k.points; ++p) {
      const double z = k.sole_at(f, p)[2];
      if (z < -tol) {
        const int body = contacts.points[static_cast<std::size_t>(p)].body;
        const char* n = mj_id2name(m, mjOBJ_BODY, body);
        log.add("floor_penetration", body, f, -z, tol,
                fmt("contact point %.0f %.3f m below the floor", p, -z) + " on " + (n ? n : "body"));
      }
    }
    const double z = k.min_body_z[static_cast<std::size_t>(f)];
    if (z < -tol) {
      const int body = k.min_body[static_cast<std::size_t>(f)];
      const char* n = mj_id2name(m, mjOBJ_BODY, body);
      log.add("floor_penetration", body, f, -z, tol, std::string(n ? n : "body") + fmt1(" origin %.3f m below the floor", -z));
    }
  }
}

}  // namespace han::validator::stage1
