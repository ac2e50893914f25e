// config/gate.json: tracker, fall criterion, bands and stage-1 thresholds in one object.
#include <fstream>
#include <sstream>

#include "gate_json.h"
#include "han/validator/gate.h"
#include "han/validator/stage1.h"

namespace han::validator {
namespace {

// The stage-1 thresholds the gate lets config change (stage1.h documents each).
std::optional<Error> read_stage1(const nlohmann::json& j, Stage1Config& c) {
  JsonFields f(j, "stage1");
  f.number("smoothing_cutoff_hz", c.smoothing_cutoff_hz, 0, 1000);
  f.number("min_violation_s", c.min_violation_s, 0, 10);
  f.number("max_root_jump_m", c.max_root_jump_m, 0, 100);
  f.number("joint_limit_tolerance_rad", c.joint_limit_tolerance_rad, 0, 10);
  f.number("max_joint_speed_rad_s", c.max_joint_speed_rad_s, 0, 1e4);
  f.number("max_joint_acc_rad_s2", c.max_joint_acc_rad_s2, 0, 1e6);
  f.number("max_root_speed_m_s", c.max_root_speed_m_s, 0, 1e4);
  f.number("max_root_acc_m_s2", c.max_root_acc_m_s2, 0, 1e6);
  f.number("max_root_angular_speed_rad_s", c.max_root_angular_speed_rad_s, 0, 1e4);
  f.number("floor_penetration_tolerance_m", c.floor_penetration_tolerance_m, 0, 10);
  f.number("max_root_tilt_deg", c.max_root_tilt_deg, 0, 180);
  f.number("torque_window_s", c.torque_window_s, 0, 100);
  f.number("max_window_torque_ratio", c.max_window_torque_ratio, 0, 1e4);
  f.number("contact_height_on_m", c.contact_height_on_m, 0, 1);
  f.number("contact_height_off_m", c.contact_height_off_m, 0, 1);
  f.number("contact_speed_on_m_s", c.contact_speed_on_m_s, 0, 100);
  f.number("contact_speed_off_m_s", c.contact_speed_off_m_s, 0, 100);
  f.number("contact_flag_max_height_m", c.contact_flag_max_height_m, 0, 1);
  f.number("static_contact_height_on_m", c.static_contact_height_on_m, 0, 1);
  f.number("static_contact_height_off_m", c.static_contact_height_off_m, 0, 1);
  f.number("static_contact_margin_s", c.static_contact_margin_s, 0, 10);
  f.number("skate_median_half_s", c.skate_median_half_s, 0, 10);
  f.number("body_support_height_m", c.body_support_height_m, 0, 1);
  f.number("residual_window_s", c.residual_window_s, 0.01, 100);
  f.number("friction", c.dynamics.friction, 0, 10);
  f.integer("pyramid_edges", c.dynamics.pyramid_edges, 3, 64);
  f.number("torque_length_m", c.dynamics.torque_length_m, 1e-3, 100);
  f.number("regularization", c.dynamics.regularization, 0, 1);
  f.number("id_rate_hz", c.id_rate_hz, 0, 2000);
  return f.finish();
}

}  // namespace

Result<Stage1Config> stage1_config_from_json(const nlohmann::json& j) {
  Stage1Config c;
  if (auto e = read_stage1(j, c)) return *e;
  return c;
}

nlohmann::json to_json(const Stage1Config& c) {
  return {{"smoothing_cutoff_hz", c.smoothing_cutoff_hz},
          {"min_violation_s", c.min_violation_s},
          {"max_root_jump_m", c.max_root_jump_m},
          {"joint_limit_tolerance_rad", c.joint_limit_tolerance_rad},
          {"max_joint_speed_rad_s", c.max_joint_speed_rad_s},
          {"max_joint_acc_rad_s2", c.max_joint_acc_rad_s2},
          {"max_root_speed_m_s", c.max_root_speed_m_s},
          {"max_root_acc_m_s2", c.max_root_acc_m_s2},
          {"max_root_angular_speed_rad_s", c.max_root_angular_speed_rad_s},
          {"floor_penetration_tolerance_m", c.floor_penetration_tolerance_m},
          {"max_root_tilt_deg", c.max_root_tilt_deg},
          {"torque_window_s", c.torque_window_s},
          {"max_window_torque_ratio", c.max_window_torque_ratio},
          {"contact_height_on_m", c.contact_height_on_m},
          {"contact_height_off_m", c.contact_height_off_m},
          {"contact_speed_on_m_s", c.contact_speed_on_m_s},
          {"contact_speed_off_m_s", c.contact_speed_off_m_s},
          {"contact_flag_max_height_m", c.contact_flag_max_height_m},
          {"static_contact_height_on_m", c.static_contact_height_on_m},
          {"static_contact_height_off_m", c.static_contact_height_off_m},
          {"static_contact_margin_s", c.static_contact_margin_s},
          {"skate_median_half_s", c.skate_median_half_s},
          {"body_support_height_m", c.body_support_height_m},
          {"residual_window_s", c.residual_window_s},
          {"friction", c.dynamics.friction},
          {"pyramid_edges", c.dynamics.pyramid_edges},
          {"torque_length_m", c.dynamics.torque_length_m},
          {"regularization", c.dynamics.regularization},
          {"id_rate_hz", c.id_rate_hz}};
}

Result<GateConfig> gate_config_from_json(const nlohmann::json& j) {
  GateConfig c;
  JsonFields top(j, "gate");
  top.skip("tracker");
  top.skip("fall");
  top.skip("bands");
  top.skip("stage1");
  top.skip("comment");
  if (auto e = top.finish()) return *e;
  const auto empty = nlohmann::json::object();
  auto sub = [&](const char* k) -> const nlohmann::json& { return j.contains(k) ? j.at(k) : empty; };
  auto tracker = tracker_config_from_json(sub("tracker"), "tracker");
  if (!tracker) return tracker.error();
  auto fall = fall_criterion_from_json(sub("fall"), "fall");
  if (!fall) return fall.error();
  auto bands = band_config_from_json(sub("bands"), "bands");
  if (!bands) return bands.error();
  auto s1 = stage1_config_from_json(sub("stage1"));
  if (!s1) return s1.error();
  c.tracker = *tracker;
  c.fall = *fall;
  c.bands = *bands;
  c.stage1 = *s1;
  return c;
}

Result<GateConfig> load_gate_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error("config_invalid", "cannot read " + path, path);
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded()) return make_error("config_invalid", "not JSON: " + path, path);
  return gate_config_from_json(j);
}

nlohmann::json to_json(const GateConfig& c) {
  return {{"tracker", to_json(c.tracker)}, {"fall", to_json(c.fall)}, {"bands", to_json(c.bands)},
          {"stage1", to_json(c.stage1)}};
}

std::string default_gate_config_path() { return std::string(HAN_CONFIG_DIR) + "/gate.json"; }

}  // namespace han::validator
