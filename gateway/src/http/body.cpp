#include "body.h"

#include <array>
#include <charconv>

namespace han::gateway::http {

namespace {

Answer missing(const std::string& key) { return error_answer(400, "missing_field", key + " is required", key); }
Answer invalid(const std::string& key, const std::string& why) { return error_answer(400, "invalid_field", key + " " + why, key); }

std::optional<std::uint64_t> parse_u64(std::string_view s) {
  std::uint64_t v = 0;
  if (s.empty() || (s.size() > 1 && s[0] == '0')) return std::nullopt;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

Got<nlohmann::json> json_object_body(const Request& req) {
  auto j = nlohmann::json::parse(req.body, nullptr, false);
  if (j.is_discarded()) return error_answer(400, "invalid_json", "the body is not valid JSON", "body");
  if (!j.is_object()) return error_answer(400, "invalid_json", "the body must be a JSON object", "body");
  return j;
}

Got<std::string> string_field(const nlohmann::json& obj, const std::string& key) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return missing(key);
  if (!it->is_string()) return invalid(key, "must be a string");
  return it->get<std::string>();
}

Got<std::uint64_t> u64_field(const nlohmann::json& obj, const std::string& key) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return missing(key);
  if (it->is_number_unsigned()) return it->get<std::uint64_t>();
  if (it->is_string()) {
    if (auto v = parse_u64(it->get_ref<const std::string&>())) return *v;
  }
  return invalid(key, "must be an unsigned 64-bit integer (a number or a decimal string)");
}

Got<Address> address_field(const nlohmann::json& obj, const std::string& key) {
  auto s = string_field(obj, key);
  if (auto* a = refusal(s)) return *a;
  auto addr = Address::parse(std::get<std::string>(s));
  if (!addr) return invalid(key, "is not an address: " + addr.error().detail);
  return *addr;
}

Got<uint256> amount_field(const nlohmann::json& obj, const std::string& key) {
  auto s = string_field(obj, key);
  if (auto* a = refusal(s)) return *a;
  auto v = parse_uint256_decimal(std::get<std::string>(s));
  if (!v) return invalid(key, "must be a decimal string of wei: " + v.error().detail);
  return *v;
}

Got<std::uint64_t> u64_query(const Request& req, const std::string& key, std::optional<std::uint64_t> fallback) {
  const auto it = req.query.find(key);
  if (it == req.query.end()) {
    if (fallback) return *fallback;
    return error_answer(400, "missing_field", "query parameter " + key + " is required", key);
  }
  if (auto v = parse_u64(it->second)) return *v;
  return error_answer(400, "invalid_field", "query parameter " + key + " must be an unsigned integer", key);
}

Got<Address> address_param(const Request& req, const std::string& key) {
  auto addr = Address::parse(req.params.at(key));
  if (!addr) return error_answer(400, "invalid_address", "not an address: " + addr.error().detail, key);
  return *addr;
}

int status_for(const Error& e) {
  static const std::array<const char*, 10> kConflicts = {
      "lock_exists", "no_lock", "lock_expired", "lock_not_expired", "unlock_not_later", "device_already_bound",
      "event_id_conflict", "signing_conflict", "key_id_exists", "out_of_order"};
  for (const char* c : kConflicts) {
    if (e.code == c) return 409;
  }
  if (e.code == "unauthorized" || e.code == "invalid_binding_signature") return 401;
  if (e.code == "claims_disabled") return 403;
  if (e.code == "db_busy") return 503;
  if (e.code.rfind("db_", 0) == 0 || e.code == "read_only" || e.code == "schema_too_new") return 500;
  return 400;
}

Answer library_error(const Error& e) {
  Answer a = error_answer(status_for(e), e);
  if (a.status == 503) a.retry_after_s = 1;
  return a;
}

}  // namespace han::gateway::http
