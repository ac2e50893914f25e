// profile.json → RobotProfile: every field present and well-typed, errors naming the field.
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "han/validator/robot.h"

namespace han::validator {
namespace {

using nlohmann::json;

Error invalid_profile(const std::string& field, const std::string& detail) {
  return make_error("robot_profile_invalid", detail, field);
}

// Each reader returns an Error (field-named) or nothing, writing into `out`.
std::optional<Error> read_string(const json& j, const std::string& key, const std::string& field,
                                 std::string& out) {
  if (!j.contains(key)) return invalid_profile(field, "missing");
  if (!j[key].is_string() || j[key].get<std::string>().empty()) return invalid_profile(field, "must be a non-empty string");
  out = j[key].get<std::string>();
  return std::nullopt;
}

std::optional<Error> read_strings(const json& j, const std::string& key, const std::string& field,
                                  std::vector<std::string>& out) {
  if (!j.contains(key)) return invalid_profile(field, "missing");
  if (!j[key].is_array() || j[key].empty()) return invalid_profile(field, "must be a non-empty array of strings");
  for (std::size_t i = 0; i < j[key].size(); ++i) {
    const json& v = j[key][i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (!v.is_string() || v.get<std::string>().empty()) return invalid_profile(at, "must be a non-empty string");
    out.push_back(v.get<std::string>());
  }
  return std::nullopt;
}

std::optional<Error> read_numbers(const json& j, const std::string& key, const std::string& field,
                                  std::vector<double>& out) {
  if (!j.contains(key)) return invalid_profile(field, "missing");
  if (!j[key].is_array()) return invalid_profile(field, "must be an array of numbers");
  for (std::size_t i = 0; i < j[key].size(); ++i) {
    const json& v = j[key][i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      return invalid_profile(field + "[" + std::to_string(i) + "]", "must be a finite number");
    }
    out.push_back(v.get<double>());
  }
  return std::nullopt;
}

template <std::size_t N>
std::optional<Error> read_fixed(const json& j, const std::string& key, const std::string& field,
                                std::array<double, N>& out) {
  std::vector<double> v;
  if (auto e = read_numbers(j, key, field, v)) return e;
  if (v.size() != N) return invalid_profile(field, "must have " + std::to_string(N) + " numbers");
  std::copy(v.begin(), v.end(), out.begin());
  return std::nullopt;
}

std::optional<Error> read_foot(const json& feet, const std::string& side, FootProfile& out) {
  const std::string field = "feet." + side;
  if (!feet.contains(side) || !feet[side].is_object()) return invalid_profile(field, "missing or not an object");
  const json& f = feet[side];
  if (auto e = read_string(f, "body", field + ".body", out.body)) return e;
  if (auto e = read_strings(f, "sites", field + ".sites", out.sites)) return e;
  if (out.sites.size() % 2 != 0) return invalid_profile(field + ".sites", "needs heel and toe halves (an even count)");
  if (!f.contains("site_radius")) return invalid_profile(field + ".site_radius", "missing");
  if (!f["site_radius"].is_number() || f["site_radius"].get<double>() < 0) {
    return invalid_profile(field + ".site_radius", "must be a non-negative number");
  }
  out.site_radius = f["site_radius"].get<double>();
  return std::nullopt;
}

std::optional<Error> read_pose(const json& j, std::size_t joint_count, NominalPose& out) {
  if (!j.contains("nominal_pose") || !j["nominal_pose"].is_object()) {
    return invalid_profile("nominal_pose", "missing or not an object");
  }
  const json& p = j["nominal_pose"];
  if (auto e = read_fixed(p, "root_pos", "nominal_pose.root_pos", out.root_pos)) return e;
  if (auto e = read_fixed(p, "root_quat_wxyz", "nominal_pose.root_quat_wxyz", out.root_quat_wxyz)) return e;
  const auto& q = out.root_quat_wxyz;
  if (std::abs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) > 1e-6) {
    return invalid_profile("nominal_pose.root_quat_wxyz", "must be a unit quaternion");
  }
  if (auto e = read_numbers(p, "joints", "nominal_pose.joints", out.joints)) return e;
  if (out.joints.size() != joint_count) return invalid_profile("nominal_pose.joints", "must have one angle per joint");
  return std::nullopt;
}

std::optional<Error> read_profile(const json& j, RobotProfile& p) {
  if (!j.is_object()) return invalid_profile("", "profile must be a JSON object");
  if (auto e = read_string(j, "name", "name", p.name)) return e;
  if (auto e = read_string(j, "mjcf", "mjcf", p.mjcf)) return e;
  if (auto e = read_string(j, "root_body", "root_body", p.root_body)) return e;
  if (auto e = read_strings(j, "joints", "joints", p.joints)) return e;
  if (auto e = read_numbers(j, "torque_limits", "torque_limits", p.torque_limits)) return e;
  if (p.torque_limits.size() != p.joints.size()) return invalid_profile("torque_limits", "must have one limit per joint");
  for (std::size_t i = 0; i < p.torque_limits.size(); ++i) {
    if (p.torque_limits[i] <= 0) return invalid_profile("torque_limits[" + std::to_string(i) + "]", "must be positive");
  }
  if (!j.contains("feet") || !j["feet"].is_object()) return invalid_profile("feet", "missing or not an object");
  if (auto e = read_foot(j["feet"], "left", p.feet[0])) return e;
  if (auto e = read_foot(j["feet"], "right", p.feet[1])) return e;
  if (auto e = read_strings(j, "tracked_bodies", "tracked_bodies", p.tracked_bodies)) return e;
  return read_pose(j, p.joints.size(), p.nominal_pose);
}

}  // namespace

Result<RobotProfile> parse_robot_profile(const std::string& json_text) {
  json j = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return invalid_profile("", "profile is not valid JSON");
  RobotProfile p;
  if (auto e = read_profile(j, p)) return *e;
  return p;
}

}  // namespace han::validator
