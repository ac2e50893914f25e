// Stage 1 hard kinematic checks (SPEC §5.1) on the smoothing fit of the reference: joint limits, joint and
// root speed and acceleration, root discontinuities (teleports), floor penetration, upside-down root,
// non-finite numbers. Every peak rule reads a level the series holds for min_violation_s (one noisy frame
// of a capture is not physics); every statistic is recorded with its limit, violated or not.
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

std::string joint_name(const mjModel* m, int jnt) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, jnt);
  return n ? n : "joint " + std::to_string(jnt);
}

std::string body_name(const mjModel* m, int body) {
  const char* n = mj_id2name(m, mjOBJ_BODY, body);
  return n ? n : "body " + std::to_string(body);
}

int count_over(const std::vector<double>& x, std::size_t stride, std::size_t offset, double limit) {
  int n = 0;
  for (std::size_t i = offset; i < x.size(); i += stride) n += exceeds(x[i], limit) ? 1 : 0;
  return n;
}

// Runs one peak rule over a series: its persistent peak against `limit`.
void peak_rule(ViolationLog& log, const std::string& code, int key, const std::vector<double>& x, std::size_t stride,
               std::size_t offset, int run, double limit, const std::string& what) {
  const auto [value, frame] = persistent_peak(x, stride, offset, run);
  log.check(code, key, frame, value, limit, what, count_over(x, stride, offset, limit));
}

}  // namespace

std::pair<double, int> window_mean_peak(const std::vector<double>& x, std::size_t stride, std::size_t offset, int w) {
  const std::size_t n = stride > 0 ? x.size() / stride : 0;
  const std::size_t r = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(w, 1)), 1, std::max<std::size_t>(n, 1));
  double sum = 0, best = 0;
  int at = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sum += x[k * stride + offset];
    if (k >= r) sum -= x[(k - r) * stride + offset];
    if (k + 1 >= r && sum / static_cast<double>(r) > best) {
      best = sum / static_cast<double>(r);
      at = static_cast<int>(k + 1 - r);
    }
  }
  return {best, at};
}

int persistence_frames(const Stage1Config& c, double fps) {
  return std::max(1, static_cast<int>(std::lround(c.min_violation_s * fps)));
}

void ViolationLog::check(const std::string& code, int key, int frame, double value, double limit,
                         const std::string& detail, int count) {
  auto [w, fresh] = worst_.try_emplace(code, Reason{code, value, limit, detail});
  if (!fresh && !std::isnan(w->second.value) && (std::isnan(value) || value > w->second.value))
    w->second = Reason{code, value, limit, detail};
  if (!exceeds(value, limit)) return;
  KinematicViolation& v = violations_[{code, key}];
  v.code = code;
  v.frame = frame;
  v.count = std::max(count, 1);
  v.value = value;
  v.limit = limit;
  v.detail = detail;
}

std::vector<KinematicViolation> ViolationLog::sorted(int max_listed) const {
  std::vector<KinematicViolation> v;
  for (const auto& [key, viol] : violations_) v.push_back(viol);
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  if (max_listed > 0 && v.size() > static_cast<std::size_t>(max_listed)) v.resize(static_cast<std::size_t>(max_listed));
  return v;
}

std::vector<Reason> ViolationLog::checks() const {
  std::vector<Reason> out;
  for (const auto& [code, r] : worst_) out.push_back(r);
  return out;
}

void check_joints(const mjModel* m, const QposLayout& layout, const Motion& motion, const FittedMotion& fit,
                  const Stage1Config& c, ViolationLog& log) {
  const int run = persistence_frames(c, motion.fps);
  const std::size_t nj = layout.joint_ids.size();
  std::vector<double> excess(motion.frames.size());
  for (std::size_t j = 0; j < nj; ++j) {
    const int jnt = layout.joint_ids[j];
    const std::string name = joint_name(m, jnt);
    const double lo = m->jnt_range[2 * jnt], hi = m->jnt_range[2 * jnt + 1];
    const bool limited = m->jnt_limited[jnt] != 0;
    int first_bad = -1;
    for (std::size_t i = 0; i < motion.frames.size(); ++i) {
      const double q = motion.frames[i].joints[j];
      if (!std::isfinite(q) && first_bad < 0) first_bad = static_cast<int>(i);
      excess[i] = std::isfinite(q) ? (limited ? std::max({0.0, lo - q, q - hi}) : 0.0) : NAN;
    }
    if (first_bad >= 0) log.check("non_finite", static_cast<int>(j), first_bad, NAN, 0, name, 1);
    peak_rule(log, "joint_limit", static_cast<int>(j), excess, 1, 0, run, c.joint_limit_tolerance_rad,
              name + fmt(" beyond its range [%.3f, %.3f] rad", lo, hi));
    peak_rule(log, "joint_speed", static_cast<int>(j), fit.joint_speed, nj, j, run, c.max_joint_speed_rad_s, name);
    peak_rule(log, "joint_acc", static_cast<int>(j), fit.joint_acc, nj, j, run, c.max_joint_acc_rad_s2, name);
  }
}

void check_root(const Motion& motion, const FittedMotion& fit, const Stage1Config& c, ViolationLog& log) {
  const int run = persistence_frames(c, motion.fps);
  std::vector<double> tilt_deg, finite;
  for (const MotionFrame& f : motion.frames) {
    const auto& q = f.root_quat_wxyz;
    bool ok = true;
    for (double v : f.root_pos) ok = ok && std::isfinite(v);
    for (double v : q) ok = ok && std::isfinite(v);
    finite.push_back(ok ? 0.0 : NAN);
    const double up = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);  // world z of the root's z axis
    tilt_deg.push_back(std::acos(std::clamp(up, -1.0, 1.0)) * 180.0 / M_PI);
  }
  const auto bad = std::find_if(finite.begin(), finite.end(), [](double v) { return std::isnan(v); });
  if (bad != finite.end())
    log.check("non_finite", -1, static_cast<int>(bad - finite.begin()), NAN, 0, "root position or orientation", 1);
  peak_rule(log, "upside_down", 0, tilt_deg, 1, 0, run, c.max_root_tilt_deg, "root tilt from upright (deg)");
  peak_rule(log, "root_speed", 0, fit.root_speed, 1, 0, run, c.max_root_speed_m_s, "root speed (m/s)");
  peak_rule(log, "root_acc", 0, fit.root_acc, 1, 0, run, c.max_root_acc_m_s2, "root acceleration (m/s²)");
  peak_rule(log, "root_angular_speed", 0, fit.root_angular_speed, 1, 0, run, c.max_root_angular_speed_rad_s,
            "root angular speed (rad/s)");
  peak_rule(log, "root_jump", 0, fit.root_jump, 1, 0, run, c.max_root_jump_m,
            "raw root position away from the smoothing fit (m): a discontinuity");
}

void check_floor(const mjModel* m, const FrameKinematics& k, const ContactLayout& contacts, const Stage1Config& c,
                 int run, ViolationLog& log) {
  std::vector<double> depth(static_cast<std::size_t>(k.frames));
  for (int p = 0; p < k.points; ++p) {
    for (int f = 0; f < k.frames; ++f) depth[static_cast<std::size_t>(f)] = -k.sole_at(f, p)[2];
    const int body = contacts.points[static_cast<std::size_t>(p)].body;
    peak_rule(log, "floor_penetration", body, depth, 1, 0, run, c.floor_penetration_tolerance_m,
              "contact point " + std::to_string(p) + " on " + body_name(m, body) + " below the floor (m)");
  }
  for (int f = 0; f < k.frames; ++f) depth[static_cast<std::size_t>(f)] = -k.min_body_z[static_cast<std::size_t>(f)];
  peak_rule(log, "floor_penetration", -1, depth, 1, 0, run, c.floor_penetration_tolerance_m,
            "lowest body origin below the floor (m)");
}

}  // namespace han::validator::stage1
