// The physics gate (SPEC §5): stage 1 on the reference, stage 2 under a tracking controller (the built-in
// residual-force tracker unless another factory is given), bands. Constructed once per (robot, config,
// controller); `run` may be called from many threads at once, gives bit-identical results for the same
// motion whatever the thread or the run, and never throws.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"
#include "han/validator/bands.h"
#include "han/validator/motion.h"
#include "han/validator/robot.h"
#include "han/validator/stage1.h"
#include "han/validator/stage2.h"
#include "han/validator/tracker.h"
#include "han/validator/validator_id.h"

namespace han::validator {

/// Everything that decides the gate's numbers (config/gate.json). Part of the validatorId.
struct GateConfig {
  TrackerConfig tracker;
  FallCriterion fall;
  BandConfig bands;
  Stage1Config stage1;
};

Result<GateConfig> gate_config_from_json(const nlohmann::json& j);
/// The stage-1 thresholds config may set (field "stage1"); the rest keep stage1.h's defaults.
Result<Stage1Config> stage1_config_from_json(const nlohmann::json& j);
nlohmann::json to_json(const Stage1Config& c);
/// Reads config/gate.json (or another file). Fails with `config_invalid` naming the field.
Result<GateConfig> load_gate_config(const std::string& path);
nlohmann::json to_json(const GateConfig& c);
/// The default config file: HAN_CONFIG_DIR/gate.json.
std::string default_gate_config_path();

struct Stage2Inputs;  // validator/src/stage2_run.h: a benchmark's and a test's hook, not public API

struct GateOptions {
  /// Overrides tracker.assist_budget (0 = pure physics); finite, 0 ≤ B ≤ 10, else `assist_budget_invalid`.
  std::optional<double> assist_budget;
  bool keep_series = true;              ///< keep the per-frame series (for --report)
  /// When set, stage 2 records into it what it applied to MuJoCo each step (benchmarks: the same physics
  /// replayed with a bare mj_step loop). Not part of the result; costs a copy of the inputs per step.
  Stage2Inputs* record_inputs = nullptr;
  /// When set, called from the run's thread once per simulated second of stage 2 (and at its end) with the
  /// seconds simulated and the motion's duration: for a progress display; it cannot change the result.
  std::function<void(double simulated_s, double duration_s)> progress;
};

/// Stage-1 numbers the verdict and the report use.
struct Stage1Summary {
  std::vector<Reason> kinematic_violations;
  std::vector<Reason> checks;              ///< every kinematic check's worst value and limit (calibration)
  double smoothing_cutoff_hz = 0;
  double residual_g_mean = 0, residual_g_peak = 0;
  double foot_skate_cm_s = 0;              ///< φ
  std::vector<double> peak_torque_ratio;   ///< implied by the contact-consistent inverse dynamics
  std::vector<double> frame_residual_g;    ///< per motion frame
  std::vector<std::array<std::uint8_t, 4>> frame_contacts;  ///< inferred reference contacts per frame
};

struct GateResult {
  bool survived = false;
  double tracked_s = 0, duration_s = 0;
  double mpjpe_mm = 0, world_mpjpe_mm = 0, e_vel_mm = 0, e_acc_mm = 0;
  double foot_skate_cm_s = 0, sim_foot_skate_cm_s = 0;
  double residual_g_mean = 0, residual_g_peak = 0;
  double residual_g_window_peak = 0;  ///< max over stage1.residual_window_s windows of the mean
  double assist_budget = 0, assist_g_mean = 0, assist_g_peak = 0;
  Band band = Band::reject;
  std::string band_name;
  double multiplier = 0;
  std::vector<Reason> reasons;  ///< why not a higher band (empty for A)
  std::string fall_reason;
  Bytes32 episode_hash;       ///< keccak256 of the canonical motion bytes
  Bytes32 validator_id;       ///< for the budget actually used
  double sim_seconds = 0;
  double wall_seconds = 0;    ///< not a metric: excluded from metrics_json
  Stage1Summary stage1;
  Stage2Result stage2;
};

/// The `hanctl validate --json` object: every metric, plus wall_seconds.
nlohmann::json to_json(const GateResult& r);
/// The same without wall_seconds: identical bytes for identical inputs (the determinism contract).
nlohmann::json metrics_json(const GateResult& r);

class Gate {
 public:
  /// Copies the robot and makes the gate's own model of it (timestep 1/tracker.pd_rate_hz, actuator
  /// ctrl/force limits off: the controller keeps the torque each joint receives within its limit and
  /// stage 2 reports any excess). `controller` makes the controller of each run; empty = the built-in
  /// tracker with config.tracker. The validatorId of the default budget is computed here, once.
  static Result<Gate> create(Robot robot, GateConfig config,
                             std::shared_ptr<const ControllerFactory> controller = nullptr);

  /// Runs both stages and the bands. Errors only for inputs the gate cannot run (joint count mismatch,
  /// an invalid assist budget, a MuJoCo error); a motion that fails is an ordinary GateResult.
  Result<GateResult> run(const Motion& motion, const GateOptions& options = {}) const;

  const Robot& robot() const { return robot_; }
  const GateConfig& config() const { return config_; }
  /// validatorId parts for `assist_budget` (the default budget's, computed at create, when empty or
  /// equal to it). Hashes the controller's name and params, the fall criterion, bands, stage-1
  /// thresholds, the timestep, and the robot's MJCF and profile bytes.
  ValidatorIdParts validator_id(std::optional<double> assist_budget = std::nullopt) const;

 private:
  Gate(Robot robot, GateConfig config, std::shared_ptr<const ControllerFactory> controller)
      : robot_(std::move(robot)), config_(std::move(config)), controller_(std::move(controller)) {}
  ValidatorIdParts compute_validator_id(double assist_budget) const;
  Result<GateResult> run_unguarded(const Motion& motion, const GateOptions& options) const;

  Robot robot_;
  GateConfig config_;
  std::shared_ptr<const ControllerFactory> controller_;
  ValidatorIdParts default_id_;
};

}  // namespace han::validator
