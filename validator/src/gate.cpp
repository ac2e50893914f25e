// The gate: stage 1, the tracking reference, stage 2 under the gate's controller, bands, identity.
#include "han/validator/gate.h"
#include "mujoco_env.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "stage2_run.h"
#include "tracking_reference.h"
#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

// The gate's own copy of the robot model, shared read-only by every run: the control period as timestep
// (the robot's MJCF may say otherwise), and the actuators as raw torque motors. A ctrl or force clamp
// would cut the command before MuJoCo's implicit damping is subtracted, taking authority away from a
// joint that is inside its limit; the controller bounds the received torque instead (controller.h).
Result<ModelPtr> gate_model(const mjModel* m, double pd_rate_hz) {
  return guarded_mujoco("model_copy_failed", "robot", [&]() -> Result<ModelPtr> {
    ModelPtr copy(mj_copyModel(nullptr, m), ModelDeleter{});
    mjModel* g = const_cast<mjModel*>(copy.get());  // ours alone until returned
    g->opt.timestep = 1.0 / pd_rate_hz;
    for (int a = 0; a < g->nu; ++a) {
      g->actuator_ctrllimited[a] = 0;
      g->actuator_forcelimited[a] = 0;
    }
    return copy;
  });
}

bool valid_budget(double b) { return std::isfinite(b) && b >= 0 && b <= 10; }

Stage1Summary summarize(const Stage1Result& s1) {
  Stage1Summary s;
  for (const auto& v : s1.violations) s.kinematic_violations.push_back(v.as_reason());
  s.checks = s1.checks;
  s.smoothing_cutoff_hz = s1.smoothing_cutoff_hz;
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
  in.residual_g_window_peak = r.residual_g_window_peak;
  in.assist_g_mean = r.assist_g_mean;
  BandVerdict v = assign_band(in, bc);
  r.band = v.band;
  r.band_name = v.name;
  r.multiplier = v.multiplier;
  r.reasons = std::move(v.reasons);
  if (!r.survived) r.reasons.push_back(fall_reason(r.stage2));
}

}  // namespace

Result<Gate> Gate::create(Robot robot, GateConfig config, std::shared_ptr<const ControllerFactory> controller) {
  install_mujoco_handlers();
  if (!robot.model) return make_error("robot_profile_invalid", "robot has no model", "robot");
  if (robot.actuator_ids.size() != robot.profile.joints.size()) {
    return make_error("robot_profile_invalid", "every joint needs an actuator", "robot.joints");
  }
  if (!valid_budget(config.tracker.assist_budget)) {
    return make_error("config_invalid", "assist budget must be finite, 0 to 10", "tracker.assist_budget");
  }
  auto model = gate_model(robot.model.get(), config.tracker.pd_rate_hz);
  if (!model) return model.error();
  robot.model = std::move(*model);
  if (!controller) controller = residual_force_tracker_factory(config.tracker);
  Gate gate(std::move(robot), std::move(config), std::move(controller));
  // A plugged-in factory may throw (bad_alloc, its own bug): an error here, never an exception.
  auto id = guarded_mujoco("controller_failed", "controller", [&]() -> Result<ValidatorIdParts> {
    return gate.compute_validator_id(gate.config_.tracker.assist_budget);
  });
  if (!id) return id.error();
  gate.default_id_ = std::move(*id);
  return gate;
}

ValidatorIdParts Gate::compute_validator_id(double assist_budget) const {
  const auto ctl = controller_->make(robot_, assist_budget);
  const nlohmann::json params = {
      {"controller", {{"name", ctl->name()}, {"params", ctl->params()}}},
      {"assist_budget", assist_budget},
      {"timestep_s", robot_.model->opt.timestep},
      {"reference_smoothing_s", config_.tracker.reference_smoothing_s},
      {"reference_dynamics_stride", config_.tracker.reference_dynamics_stride},
      {"fall", to_json(config_.fall)},
      {"bands", to_json(config_.bands)},
      {"stage1", to_json(config_.stage1)}};
  return make_validator_id(robot_.profile.name, robot_.model_bytes, robot_.profile_bytes, params);
}

ValidatorIdParts Gate::validator_id(std::optional<double> assist_budget) const {
  if (!assist_budget || *assist_budget == config_.tracker.assist_budget) return default_id_;
  return compute_validator_id(*assist_budget);
}

Result<GateResult> Gate::run(const Motion& motion, const GateOptions& options) const {
  if (options.assist_budget && !valid_budget(*options.assist_budget)) {
    return make_error("assist_budget_invalid", "assist budget must be a finite number from 0 to 10", "assist_budget");
  }
  return guarded_mujoco("simulation_failed", "gate", [&] { return run_unguarded(motion, options); });
}

Result<GateResult> Gate::run_unguarded(const Motion& motion, const GateOptions& options) const {
  const auto t0 = std::chrono::steady_clock::now();
  if (motion.joint_count != static_cast<int>(robot_.profile.joints.size())) {
    return make_error("motion_joint_count", "motion joint count differs from the robot's", "frames[0].joints");
  }
  const mjModel* m = robot_.model.get();
  // One scratch mjData for stage 1 and the reference: making one is a large allocation (its arena).
  const DataPtr scratch = make_data(m);
  auto s1 = run_stage1(robot_, motion, config_.stage1, scratch.get());
  if (!s1) return s1.error();
  auto ref = build_tracking_reference(robot_, m, motion, *s1, config_.stage1, config_.tracker.reference_smoothing_s,
                                      config_.tracker.reference_dynamics_stride, scratch.get());
  if (!ref) return ref.error();
  const double budget = options.assist_budget.value_or(config_.tracker.assist_budget);
  auto controller = controller_->make(robot_, budget);
  auto s2 = run_stage2(robot_, m, *ref, *controller, config_.fall, motion.fps, options.record_inputs,
                       options.progress);
  if (!s2) return s2.error();

  GateResult r;
  r.stage1 = summarize(*s1);
  r.residual_g_mean = s1->residual_g_mean;
  r.residual_g_peak = s1->residual_g_peak;
  r.residual_g_window_peak = s1->residual_g_window_peak;
  r.foot_skate_cm_s = s1->foot_skate_cm_s;
  r.assist_budget = budget;
  r.stage2 = std::move(*s2);
  copy_stage2(r.stage2, r);
  apply_bands(config_.bands, r);
  if (!options.keep_series) {
    r.stage2.frames.clear();
    r.stage2.frame_torques.clear();
    r.stage1.frame_residual_g.clear();
    r.stage1.frame_contacts.clear();
  }
  r.episode_hash = episode_hash(motion);
  r.validator_id = validator_id(budget).id;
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
          {"residual_g_window_peak", r.residual_g_window_peak},
          {"assist_budget_g", r.assist_budget},
          {"assist_g_mean", r.assist_g_mean},
          {"assist_g_peak", r.assist_g_peak},
          {"band", r.band},
          {"band_name", r.band_name},
          {"multiplier", r.multiplier},
          {"reasons", r.reasons},
          {"fall_reason", r.fall_reason},
          {"kinematic_violations", r.stage1.kinematic_violations},
          {"stage1_checks", r.stage1.checks},
          {"peak_torque_ratio_stage1", r.stage1.peak_torque_ratio},
          {"peak_torque_ratio_sim", r.stage2.peak_torque_ratio},
          {"torque_excess_worst", r.stage2.torque_excess_worst},
          {"torque_excess_mean", r.stage2.torque_excess_mean},
          {"torque_excess_steps_over_5pct", r.stage2.torque_excess_steps_over_5pct},
          {"episode_hash", r.episode_hash.hex()},
          {"validator_id", r.validator_id.hex()},
          {"sim_seconds", r.sim_seconds}};
}

nlohmann::json to_json(const GateResult& r) {
  nlohmann::json j = metrics_json(r);
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

}  // namespace han::validator
