// Stage 1 of the gate: kinematic checks, contacts, contact-consistent inverse dynamics, foot skate.
#include "stage1_result.h"
#include "mujoco_env.h"

#include <algorithm>
#include <cmath>

#include "contact_dynamics.h"
#include "stage1_internal.h"

namespace han::validator {

std::string KinematicViolation::reason() const {
  return code + " at frame " + std::to_string(frame) + ": " + detail +
         (count > 1 ? " (" + std::to_string(count) + " frames)" : "");
}

Reason KinematicViolation::as_reason() const {
  return {code, value, limit, detail + " (frame " + std::to_string(frame) +
                                  (count > 1 ? ", " + std::to_string(count) + " frames)" : ")")};
}

namespace {

using stage1::GroupFlags;

// The states the dynamics run on: the raw frames (rate 0) or a resampling, and for each the frame whose
// contact flags apply.
struct Samples {
  StateTrajectory states;
  std::vector<int> frame;
};

Result<Samples> id_samples(const Motion& motion, const QposLayout& layout, const mjModel* m, double rate_hz) {
  const double rate = rate_hz > 0 ? rate_hz : motion.fps;
  auto s = resample(motion, layout, m, rate);
  if (!s) return s.error();
  Samples out{std::move(s).value(), {}};
  const int last = static_cast<int>(motion.frames.size()) - 1;
  for (int k = 0; k < out.states.count; ++k)
    out.frame.push_back(std::min(last, static_cast<int>(std::lround(out.states.time_at(k) * motion.fps))));
  return out;
}

// Max of the running mean over `window` samples (the whole series when shorter).
double window_peak(const std::vector<double>& v, double window) {
  return stage1::window_mean_peak(v, 1, 0, static_cast<int>(std::lround(window))).first;
}

void run_dynamics(const Robot& robot, const QposLayout& layout, const ContactLayout& contacts,
                  const Samples& samples, const GroupFlags& flags, const Stage1Config& config, mjData* d,
                  Stage1Result& r) {
  const mjModel* m = robot.model.get();
  ContactDynamics dyn(m, layout, config.dynamics);
  const double mg = mass_of(m) * gravity_of(m);  // the unit the tracker's assist is measured in too
  const std::size_t nj = layout.joint_dof_adr.size();
  const int count = samples.states.count;
  Stage1Series& s = r.series;
  s.joint_torque.resize(static_cast<std::size_t>(count) * nj);
  r.peak_torque_ratio.assign(nj, 0.0);
  std::vector<ContactPoint> active;
  active.reserve(contacts.points.size() + static_cast<std::size_t>(m->ngeom));
  std::vector<std::uint8_t> excluded(static_cast<std::size_t>(m->nbody), 0);
  excluded[0] = 1;
  for (const ContactPoint& p : contacts.points) excluded[static_cast<std::size_t>(p.body)] = 1;
  int with_contact = 0, with_body = 0;
  for (int k = 0; k < count; ++k) {
    const auto& f = flags[static_cast<std::size_t>(samples.frame[static_cast<std::size_t>(k)])];
    active.clear();
    for (const ContactPoint& p : contacts.points)
      if (f[static_cast<std::size_t>(p.group)]) active.push_back(p);
    if (config.body_support_height_m > 0) {
      const std::size_t feet = active.size();
      std::copy(samples.states.qpos_at(k), samples.states.qpos_at(k) + m->nq, d->qpos);
      mj_kinematics(m, d);
      body_support_points(m, d, excluded, config.body_support_height_m, active);
      with_body += active.size() > feet ? 1 : 0;
    }
    with_contact += active.empty() ? 0 : 1;
    const auto& res = dyn.solve(d, samples.states.qpos_at(k), samples.states.qvel_at(k),
                                samples.states.qacc_at(k), active);
    s.time_s.push_back(samples.states.time_at(k));
    s.frame.push_back(samples.frame[static_cast<std::size_t>(k)]);
    s.root_height_m.push_back(samples.states.qpos_at(k)[layout.root_qpos_adr + 2]);
    s.contacts.push_back(f);
    s.residual_g.push_back(res.residual_force_n / mg);
    s.residual_torque_nm.push_back(res.residual_torque_nm);
    double ratio = 0;
    for (std::size_t j = 0; j < nj; ++j) {
      s.joint_torque[static_cast<std::size_t>(k) * nj + j] = res.joint_torque[j];
      const double lim = j < robot.profile.torque_limits.size() ? robot.profile.torque_limits[j] : 0.0;
      if (lim <= 0) continue;
      const double rj = std::abs(res.joint_torque[j]) / lim;
      r.peak_torque_ratio[j] = std::max(r.peak_torque_ratio[j], rj);
      ratio = std::max(ratio, rj);
    }
    s.torque_ratio.push_back(ratio);
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  auto peak = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  r.residual_g_mean = mean(s.residual_g);
  r.residual_g_peak = peak(s.residual_g);
  r.residual_g_window_peak = window_peak(s.residual_g, config.residual_window_s * samples.states.rate_hz);
  r.torque_ratio_window_peak = window_peak(s.torque_ratio, config.residual_window_s * samples.states.rate_hz);
  r.residual_torque_nm_mean = mean(s.residual_torque_nm);
  r.residual_torque_nm_peak = peak(s.residual_torque_nm);
  r.contact_fraction = count > 0 ? static_cast<double>(with_contact) / count : 0.0;
  r.body_support_fraction = count > 0 ? static_cast<double>(with_body) / count : 0.0;
  for (std::size_t j = 0; j < nj; ++j)
    if (r.peak_torque_ratio[j] > r.peak_torque_ratio_max) {
      r.peak_torque_ratio_max = r.peak_torque_ratio[j];
      r.peak_torque_joint = static_cast<int>(j);
    }
}

}  // namespace

Result<Stage1Result> run_stage1(const Robot& robot, const Motion& motion, const Stage1Config& config,
                                mjData* scratch) {
  if (motion.joint_count != static_cast<int>(robot.joint_qpos_adr.size()) || motion.frames.size() < 2)
    return make_error("stage1_joint_count", "the motion's joint count differs from the robot's", "joints");
  auto layout = qpos_layout(robot);
  if (!layout) return layout.error();
  auto contacts = contact_layout(robot);
  if (!contacts) return contacts.error();
  const mjModel* m = robot.model.get();
  Stage1Result r;
  try {
    DataPtr own;
    mjData* d = scratch != nullptr ? scratch : (own = make_data(m)).get();
    const auto kin = stage1::frame_kinematics(m, d, *layout, motion, *contacts);
    const auto fit = stage1::fit_motion(motion, config.smoothing_cutoff_hz);
    r.smoothing_cutoff_hz = fit.cutoff_hz;
    stage1::ViolationLog log;
    stage1::check_joints(m, *layout, motion, fit, config, log);
    stage1::check_root(motion, fit, config, log);
    stage1::check_floor(m, kin, *contacts, config, stage1::persistence_frames(config, motion.fps), log);
    const auto groups = stage1::group_motion(kin, *contacts, motion.fps);
    r.contacts_from_flags = motion.has_contacts();
    r.foot_skate_cm_s = stage1::foot_skate_cm_s(groups, stage1::static_contacts(motion, groups, config),
                                                static_cast<int>(std::lround(config.skate_median_half_s * motion.fps)));
    // The dynamics read the fit too: the forces of the motion, not of its capture noise.
    auto samples = id_samples(config.smoothing_cutoff_hz > 0 ? fit.smoothed : motion, *layout, m, config.id_rate_hz);
    if (!samples) return samples.error();
    run_dynamics(robot, *layout, *contacts, *samples, stage1::dynamic_contacts(motion, groups, config), config, d, r);
    stage1::check_torques(robot, r.series, samples->states.rate_hz, config, log);
    r.checks = log.checks();
    r.violations = log.sorted(config.max_violations_listed);
    for (const auto& v : r.violations) r.reasons.push_back(v.reason());
    r.kinematic_ok = r.violations.empty();
  } catch (const MujocoError& e) {
    return make_error("mujoco_error", e.what(), "");
  }
  return r;
}

}  // namespace han::validator
