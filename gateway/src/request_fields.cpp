#include "han/gateway/request_fields.h"

namespace han::gateway {

Status only_known_fields(const nlohmann::json& body, const std::set<std::string>& known) {
  for (const auto& [key, v] : body.items()) {
    if (!known.count(key)) return make_error("unknown_field", key + " is not a request field", key);
  }
  return ok_status();
}

Result<std::string> text_field(const nlohmann::json& body, const std::string& key, bool required) {
  auto it = body.find(key);
  if (it == body.end() || it->is_null()) {
    if (required) return make_error("missing_field", key + " is required", key);
    return std::string();
  }
  const auto invalid = [&key](const std::string& why) { return make_error("invalid_field", key + " " + why, key); };
  if (!it->is_string()) return invalid("must be a string");
  const auto& s = it->get_ref<const std::string&>();
  if (s.size() > kMaxTextBytes) return invalid("is longer than " + std::to_string(kMaxTextBytes) + " bytes");
  for (unsigned char ch : s) {
    if (ch < 0x20 || ch == 0x7f) return invalid("contains a control character");
  }
  if (required && s.empty()) return invalid("must not be empty");
  return s;
}

}  // namespace han::gateway
