// JSON motion encoding (schema in motion_io.h).
#include <nlohmann/json.hpp>

#include "han/validator/motion_io.h"

namespace han::validator {
namespace {

using nlohmann::json;

Error type_error(const std::string& field, const char* what) {
  return make_error("motion_parse_error", std::string("expected ") + what, field);
}

template <std::size_t N>
Status read_fixed(const json& j, const std::string& field, std::array<double, N>& out) {
  if (!j.is_array()) return type_error(field, "an array");
  if (j.size() != N)
    return make_error("motion_column_count",
                      "expected " + std::to_string(N) + " numbers, got " + std::to_string(j.size()), field);
  for (std::size_t k = 0; k < N; ++k) {
    if (!j[k].is_number()) return type_error(field + "[" + std::to_string(k) + "]", "a number");
    out[k] = j[k].get<double>();
  }
  return ok_status();
}

Status read_joints(const json& j, const std::string& field, std::vector<double>& out) {
  if (!j.is_array()) return type_error(field, "an array");
  out.resize(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    if (!j[k].is_number()) return type_error(field + "[" + std::to_string(k) + "]", "a number");
    out[k] = j[k].get<double>();
  }
  return ok_status();
}

Status read_contacts(const json& j, const std::string& field, std::array<std::uint8_t, 4>& out) {
  if (!j.is_array()) return type_error(field, "an array");
  if (j.size() != 4) return make_error("motion_column_count", "expected 4 contact flags", field);
  for (std::size_t k = 0; k < 4; ++k) {
    const json& v = j[k];
    const std::string f = field + "[" + std::to_string(k) + "]";
    if (v.is_boolean()) {
      out[k] = v.get<bool>() ? 1 : 0;
    } else if (v.is_number() && (v.get<double>() == 0.0 || v.get<double>() == 1.0)) {
      out[k] = v.get<double>() == 1.0 ? 1 : 0;
    } else {
      return make_error("motion_bad_contact_flag", "a contact flag must be 0 or 1", f);
    }
  }
  return ok_status();
}

Status read_frame(const json& j, std::size_t i, MotionFrame& f) {
  const std::string base = "frames[" + std::to_string(i) + "]";
  if (!j.is_object()) return type_error(base, "an object");
  for (const char* key : {"root_pos", "root_quat_wxyz", "joints"})
    if (!j.contains(key)) return make_error("motion_parse_error", "missing field", base + "." + key);
  if (auto s = read_fixed(j["root_pos"], base + ".root_pos", f.root_pos); !s) return s;
  if (auto s = read_fixed(j["root_quat_wxyz"], base + ".root_quat_wxyz", f.root_quat_wxyz); !s) return s;
  if (auto s = read_joints(j["joints"], base + ".joints", f.joints); !s) return s;
  if (j.contains("contacts") && !j["contacts"].is_null()) {
    std::array<std::uint8_t, 4> c{};
    if (auto s = read_contacts(j["contacts"], base + ".contacts", c); !s) return s;
    f.contacts = c;
  }
  return ok_status();
}

Status check_joint_names(const json& doc, const MotionLimits& limits, std::size_t joints) {
  if (!doc.contains("joint_names")) return ok_status();
  const json& names = doc["joint_names"];
  if (!names.is_array()) return type_error("joint_names", "an array");
  if (names.size() != joints)
    return make_error("motion_joint_count", "joint_names has " + std::to_string(names.size()) + " names",
                      "joint_names");
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string f = "joint_names[" + std::to_string(k) + "]";
    if (!names[k].is_string()) return type_error(f, "a string");
    if (!limits.joint_names.empty() &&
        (k >= limits.joint_names.size() || names[k].get<std::string>() != limits.joint_names[k]))
      return make_error("motion_joint_names", "joint name differs from the robot's joint order", f);
  }
  return ok_status();
}

// nlohmann names the offending token ("number overflow parsing '1e999'"), not its offset: find it.
std::string overflow_place(std::string_view text, std::string_view what) {
  const auto a = what.find('\'');
  const auto b = what.rfind('\'');
  if (a == std::string_view::npos || b <= a) return {};
  const auto at = text.find(what.substr(a + 1, b - a - 1));
  return at == std::string_view::npos ? std::string{} : "byte " + std::to_string(at);
}

}  // namespace

Result<Motion> parse_motion_json(std::string_view text, const MotionLimits& limits) {
  if (text.size() > limits.max_bytes) return make_error("motion_too_large", "motion above the size limit");
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    return make_error("motion_parse_error", e.what(), "byte " + std::to_string(e.byte));
  } catch (const json::out_of_range& e) {
    // A number too large for a double (1e999): JSON has no NaN/inf, so this is the non-finite case.
    return make_error("motion_non_finite", e.what(), overflow_place(text, e.what()));
  }
  if (!doc.is_object()) return type_error("", "a JSON object");
  if (!doc.contains("fps") || !doc["fps"].is_number()) return type_error("fps", "a number");
  if (!doc.contains("frames") || !doc["frames"].is_array()) return type_error("frames", "an array");
  Motion m;
  m.fps = doc["fps"].get<double>();
  const json& frames = doc["frames"];
  m.frames.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (auto s = read_frame(frames[i], i, m.frames[i]); !s) return s.error();
  auto v = validate_motion(std::move(m), limits);
  if (!v) return v;
  if (auto s = check_joint_names(doc, limits, static_cast<std::size_t>(v->joint_count)); !s) return s.error();
  return v;
}

std::string write_motion_json(const Motion& m, const std::vector<std::string>& joint_names) {
  json doc;
  doc["fps"] = m.fps;
  if (!joint_names.empty()) doc["joint_names"] = joint_names;
  json frames = json::array();
  for (const MotionFrame& f : m.frames) {
    json jf;
    jf["root_pos"] = f.root_pos;
    jf["root_quat_wxyz"] = f.root_quat_wxyz;
    jf["joints"] = f.joints;
    if (f.contacts) jf["contacts"] = std::array<int, 4>{(*f.contacts)[0], (*f.contacts)[1],
                                                        (*f.contacts)[2], (*f.contacts)[3]};
    frames.push_back(std::move(jf));
  }
  doc["frames"] = std::move(frames);
  return doc.dump() + "\n";
}

}  // namespace han::validator
