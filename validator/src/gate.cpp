// The gate: stage 1, the tracking reference, stage 2 under the built-in tracker, bands, identity.
#include "han/validator/gate.h"

#include <chrono>
#include <cstdio>

#include "han/validator/tracking_reference.h"
#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

// The gate's own copy of the robot model with the control period as timestep (the robot's MJCF may
// say otherwise); shared read-only by every run.
ModelPtr model_for_rate(const mjModel* m, double pd_rate_hz) {
  mjModel* copy = mj_copyModel(nullptr, m);
  copy->opt.timestep = 1.0 / pd_rate_hz;
  return ModelPtr(copy, ModelDeleter{});
}

Stage1Summary summarize(const Stage1Result& s1) {
  Stage1Summary s;
  for (const auto& v : s1.violations) s.kinematic_violations.push_back(v.as_reason());
  s.residual_g_mean = s1.residual_g_mean;
  s.residual_g_peak = s1.residual_g_peak;
  s.foot_skate_cm_s = s1.foot_skate_cm_s;
  s.peak_torque_ratio = s1.peak_torque_ratio;
  s.frame_residual_g = s1.series.residual_g;
  s.frame_contacts = s1.series.contacts;
  return s;
}

Reason fall_reason(const Stage2Result& s2) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s at %.3f s", s2.fall_reason.c_str(), s2.tracked_s);
  return {"fall", s2.tracked_s, s2.duration_s, buf};
}

void copy_stage2(const Stage2Result& s2, GateResult& r) {
  r.survived = s2.survived;
  r.tracked_s = s2.tracked_s;
  r.duration_s = s2.duration_s;
  r.mpjpe_mm = s2.mpjpe_mm;
  r.world_mpjpe_mm = s2.world_mpjpe_mm;
  r.e_vel_mm = s2.e_vel_mm;
  r.e_acc_mm = s2.e_acc_mm;
  r.sim_foot_skate_cm_s = s2.sim_foot_skate_cm_s;
  r.assist_g_mean = s2.assist_g_mean;
  r.assist_g_peak = s2.assist_g_peak;
  r.fall_reason = s2.fall_reason;
  r.sim_seconds = s2.sim_seconds;
}

void apply_bands(const BandConfig& bc, GateResult& r) {
  BandInput in;
  in.survived = r.survived;
  in.tracked_s = r.tracked_s;
  in.mpjpe_mm = r.mpjpe_mm;
  in.foot_skate_cm_s = r.foot_skate_cm_s;
  in.kinematic_violations = r.stage1.kinematic_violations;
  in.residual_g_mean = r.residual_g_mean;
  in.residual_g_peak = r.residual_g_peak;
  in.assist_g_mean = r.assist_g_mean;
  BandVerdict v = assign_band(in, bc);
  r.band = v.band;
  r.band_name = v.name;
  r.multiplier = v.multiplier;
  r.reasons = std::move(v.reasons);
  if (!r.survived) r.reasons.push_back(fall_reason(r.stage2));
}

}  // namespace

Result<Gate> Gate::create(Robot robot, GateConfig config) {
  install_mujoco_handlers();
  if (!robot.model) return make_error("robot_profile_invalid", "robot has no model", "robot");
  if (robot.actuator_ids.size() != robot.profile.joints.size()) {
    return make_error("robot_profile_invalid", "every joint needs an actuator", "robot.joints");
  }
  robot.model = model_for_rate(robot.model.get(), config.tracker.pd_rate_hz);
  return Gate(std::move(robot), std::move(config));
}

ValidatorIdParts Gate::validator_id(std::optional<double> assist_budget) const {
  GateConfig c = config_;
  if (assist_budget) c.tracker.assist_budget = *assist_budget;
  return make_validator_id(robot_.profile.name, robot_.model_bytes, to_json(c));
}

Result<GateResult> Gate::run(const Motion& motion, const GateOptions& options) const {
  const auto t0 = std::chrono::steady_clock::now();
  if (motion.joint_count != static_cast<int>(robot_.profile.joints.size())) {
    return make_error("motion_joint_count", "motion joint count differs from the robot's", "frames[0].joints");
  }
  const mjModel* m = robot_.model.get();
  auto s1 = run_stage1(robot_, motion, config_.stage1);
  if (!s1) return s1.error();
  auto ref = build_tracking_reference(robot_, m, motion, *s1, config_.stage1);
  if (!ref) return ref.error();
  TrackerConfig tc = config_.tracker;
  if (options.assist_budget) tc.assist_budget = *options.assist_budget;
  auto controller = make_residual_force_tracker(robot_, tc);
  auto s2 = run_stage2(robot_, m, *ref, *controller, config_.fall, motion.fps);
  if (!s2) return s2.error();

  GateResult r;
  r.stage1 = summarize(*s1);
  r.residual_g_mean = s1->residual_g_mean;
  r.residual_g_peak = s1->residual_g_peak;
  r.foot_skate_cm_s = s1->foot_skate_cm_s;
  r.assist_budget = tc.assist_budget;
  r.stage2 = std::move(*s2);
  copy_stage2(r.stage2, r);
  apply_bands(config_.bands, r);
  if (!options.keep_series) {
    r.stage2.frames.clear();
    r.stage2.frame_torques.clear();
    r.stage1.frame_residual_g.clear();
    r.stage1.frame_contacts.clear();
  }
  r.episode_hash = episode_hash(motion).hex();
  r.validator_id = validator_id(tc.assist_budget).id.hex();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json metrics_json(const GateResult& r) {
  return {{"survived", r.survived},
          {"tracked_s", r.tracked_s},
          {"duration_s", r.duration_s},
          {"mpjpe_mm", r.mpjpe_mm},
          {"world_mpjpe_mm", r.world_mpjpe_mm},
          {"e_vel_mm_per_frame", r.e_vel_mm},
          {"e_acc_mm_per_frame2", r.e_acc_mm},
          {"foot_skate_cm_s", r.foot_skate_cm_s},
          {"sim_foot_skate_cm_s", r.sim_foot_skate_cm_s},
          {"residual_g_mean", r.residual_g_mean},
          {"residual_g_peak", r.residual_g_peak},
          {"assist_budget_g", r.assist_budget},
          {"assist_g_mean", r.assist_g_mean},
          {"assist_g_peak", r.assist_g_peak},
          {"band", r.band},
          {"band_name", r.band_name},
          {"multiplier", r.multiplier},
          {"reasons", r.reasons},
          {"fall_reason", r.fall_reason},
          {"kinematic_violations", r.stage1.kinematic_violations},
          {"peak_torque_ratio_stage1", r.stage1.peak_torque_ratio},
          {"peak_torque_ratio_sim", r.stage2.peak_torque_ratio},
          {"episode_hash", r.episode_hash},
          {"validator_id", r.validator_id},
          {"sim_seconds", r.sim_seconds}};
}

nlohmann::json to_json(const GateResult& r) {
  nlohmann::json j = metrics_json(r);
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

}  // namespace han::validator
