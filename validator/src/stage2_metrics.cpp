#include "stage2_metrics.h"
#include "mujoco_env.h"

#include <algorithm>
#include <cmath>

#include "tracker_centroidal.h"

namespace han::validator {
namespace {

constexpr double kExcessReported = 0.05;  // the bar: the fraction of steps more than 5 % over

double dist3(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

Stage2Metrics::Stage2Metrics(const Robot& robot, const mjModel* m, const TrackingReference& ref, double fps,
                             mjData* scratch)
    : robot_(robot), m_(m), ref_(ref), fps_(fps) {
  weight_ = mass_of(m) * gravity_of(m);
  for (int f = 0; f < 2; ++f) foot_body_[f] = mj_name2id(m, mjOBJ_BODY, robot.profile.feet[f].body.c_str());
  const int last = ref.samples() - 1;
  for (int k = 0;; ++k) {
    const int s = static_cast<int>(std::lround(k / (fps * ref.dt)));
    if (s > last) break;
    eval_steps_.push_back(s);
  }
  for (int s : eval_steps_) {
    mju_copy(scratch->qpos, ref.qpos_at(s), m->nq);
    mj_kinematics(m, scratch);
    ref_samples_.push_back(sample_of(scratch));
  }
  peak_ratio_.assign(robot.profile.joints.size(), 0.0);
  last_received_.assign(robot.profile.joints.size(), 0.0);
}

Stage2Metrics::Sample Stage2Metrics::sample_of(const mjData* d) const {
  Sample s;
  for (int b : robot_.tracked_body_ids) s.bodies.insert(s.bodies.end(), d->xpos + 3 * b, d->xpos + 3 * b + 3);
  for (int k = 0; k < 3; ++k) s.root[k] = d->xpos[3 * robot_.root_body_id + k];
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < 3; ++k) s.feet[f][k] = d->xpos[3 * foot_body_[f] + k];
  }
  return s;
}

std::array<std::uint8_t, 2> Stage2Metrics::sim_contacts(const mjData* d) const {
  std::array<std::uint8_t, 2> c{};
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m_->geom_bodyid[d->contact[i].geom1], b2 = m_->geom_bodyid[d->contact[i].geom2];
    for (int f = 0; f < 2; ++f) {
      if ((b1 == 0 && b2 == foot_body_[f]) || (b2 == 0 && b1 == foot_body_[f])) c[f] = 1;
    }
  }
  return c;
}

void Stage2Metrics::observe(const mjData* d, int step, const ControlOutput& last, double height_dev,
                            double orient_dev, double horiz_dev) {
  const std::size_t k = sim_samples_.size();
  if (k >= eval_steps_.size() || eval_steps_[k] != step) return;
  sim_samples_.push_back(sample_of(d));
  const Sample& s = sim_samples_.back();
  const Sample& r = ref_samples_[k];
  Stage2Frame f;
  f.t = step * ref_.dt;
  const std::size_t nb = s.bodies.size() / 3;
  for (std::size_t b = 0; b < nb; ++b) {
    double rel_s[3], rel_r[3];
    mju_sub3(rel_s, s.bodies.data() + 3 * b, s.root.data());
    mju_sub3(rel_r, r.bodies.data() + 3 * b, r.root.data());
    f.mpjpe_mm += 1000.0 * dist3(rel_s, rel_r) / static_cast<double>(nb);
    f.world_mpjpe_mm += 1000.0 * dist3(s.bodies.data() + 3 * b, r.bodies.data() + 3 * b) / static_cast<double>(nb);
  }
  f.root_height_m = s.root[2];
  f.ref_root_height_m = r.root[2];
  f.height_dev_m = height_dev;
  f.orient_dev_rad = orient_dev;
  f.horiz_dev_m = horiz_dev;
  f.sim_contact = sim_contacts(d);
  f.assist_force_g = mju_norm3(last.assist_force.data()) / weight_;
  f.assist_torque_g = mju_norm3(last.assist_torque.data()) / weight_;
  for (std::size_t j = 0; j < last_received_.size(); ++j) {
    f.max_torque_ratio = std::max(f.max_torque_ratio, std::abs(last_received_[j]) / robot_.profile.torque_limits[j]);
  }
  frames_.push_back(f);
  torques_.push_back(last_received_);
}

void Stage2Metrics::command(const ControlOutput& out) {
  const double a = mju_norm3(out.assist_force.data()) / weight_;
  assist_sum_ += a;
  assist_peak_ = std::max(assist_peak_, a);
  ++steps_;
}

void Stage2Metrics::received(const mjData* d, const ControlOutput& out) {
  double excess = 0;
  for (std::size_t j = 0; j < peak_ratio_.size(); ++j) {
    const auto a = static_cast<std::size_t>(robot_.actuator_ids[j]);
    const double damping = out.joint_damping.empty() ? 0.0 : out.joint_damping[a];
    last_received_[j] = out.torque[a] - damping * d->qvel[robot_.joint_dof_adr[j]];
    const double ratio = std::abs(last_received_[j]) / robot_.profile.torque_limits[j];
    peak_ratio_[j] = std::max(peak_ratio_[j], ratio);
    excess = std::max(excess, ratio - 1.0);
  }
  excess_sum_ += excess;
  excess_peak_ = std::max(excess_peak_, excess);
  if (excess > kExcessReported) ++excess_steps_;
  ++torque_steps_;
}

void Stage2Metrics::finish(Stage2Result& res) {
  std::vector<double> mp, wmp, ev, ea, skate;
  for (const Stage2Frame& f : frames_) {
    mp.push_back(f.mpjpe_mm);
    wmp.push_back(f.world_mpjpe_mm);
  }
  const std::size_t n = sim_samples_.size();
  for (std::size_t k = 1; k < n; ++k) {
    const auto& s1 = sim_samples_[k].bodies;
    const auto& s0 = sim_samples_[k - 1].bodies;
    const auto& r1 = ref_samples_[k].bodies;
    const auto& r0 = ref_samples_[k - 1].bodies;
    double e = 0, a = 0;
    const std::size_t nb = s1.size() / 3;
    for (std::size_t b = 0; b < nb; ++b) {
      double dv[3], da[3];
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * b + static_cast<std::size_t>(c);
        dv[c] = (s1[i] - s0[i]) - (r1[i] - r0[i]);
        da[c] = k >= 2 ? (s1[i] - 2 * s0[i] + sim_samples_[k - 2].bodies[i]) -
                             (r1[i] - 2 * r0[i] + ref_samples_[k - 2].bodies[i])
                       : 0.0;
      }
      e += 1000.0 * mju_norm3(dv) / static_cast<double>(nb);
      a += 1000.0 * mju_norm3(da) / static_cast<double>(nb);
    }
    ev.push_back(e);
    if (k >= 2) ea.push_back(a);
    // Simulated foot skate: while the reference says a foot is planted, how fast the simulated one slides.
    if (!ref_.contacts.empty()) {
      const auto& flags = ref_.contacts[static_cast<std::size_t>(eval_steps_[k])];
      for (int f = 0; f < 2; ++f) {
        if (flags[2 * f] == 0 && flags[2 * f + 1] == 0) continue;
        const auto& p1 = sim_samples_[k].feet[f];
        const auto& p0 = sim_samples_[k - 1].feet[f];
        skate.push_back(100.0 * std::hypot(p1[0] - p0[0], p1[1] - p0[1]) * fps_);
      }
    }
  }
  res.mpjpe_mm = mean(mp);
  res.world_mpjpe_mm = mean(wmp);
  res.e_vel_mm = mean(ev);
  res.e_acc_mm = mean(ea);
  res.sim_foot_skate_cm_s = mean(skate);
  res.peak_torque_ratio = peak_ratio_;
  res.assist_g_mean = steps_ > 0 ? assist_sum_ / static_cast<double>(steps_) : 0.0;
  res.assist_g_peak = assist_peak_;
  if (torque_steps_ > 0) {
    res.torque_excess_worst = excess_peak_;
    res.torque_excess_mean = excess_sum_ / static_cast<double>(torque_steps_);
    res.torque_excess_steps_over_5pct = static_cast<double>(excess_steps_) / static_cast<double>(torque_steps_);
  }
  res.frames = std::move(frames_);
  res.frame_torques = std::move(torques_);
}

}  // namespace han::validator
