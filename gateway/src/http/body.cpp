#include "body.h"

#include "han/eip712/json_strict.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/request_fields.h"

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

// The strict reader (eip712/json_strict.h): nlohmann's DOM copies and dumps recurse, so a small body
// nested 100 000 deep overflowed the stack of the thread that read it and killed the server; duplicate
// keys are refused, as everywhere else. The size is bounded before (server.max_body_bytes).
Got<nlohmann::json> json_object_body(const Request& req) {
  eip712::JsonLimits limits;
  limits.max_bytes = req.body.size();
  limits.max_values = req.body.size();  // a value takes at least one byte: no bound beyond the size
  auto j = eip712::parse_json_strict(req.body, limits);
  if (!j) {
    const bool malformed = j.error().code == "invalid_json";
    return error_answer(400, j.error().code, malformed ? "the body is not valid JSON" : "the body: " + j.error().detail,
                        j.error().field.empty() || malformed ? "body" : j.error().field);
  }
  if (!j->is_object()) return error_answer(400, "invalid_json", "the body must be a JSON object", "body");
  return std::move(*j);
}

Got<nlohmann::json> json_object_body(const Request& req, const std::set<std::string>& known) {
  auto body = json_object_body(req);
  if (refusal(body)) return body;
  if (auto s = only_known_fields(std::get<nlohmann::json>(body), known); !s) return error_answer(400, s.error());
  return body;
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

Got<std::string> text_field(const nlohmann::json& obj, const std::string& key) {
  auto s = gateway::text_field(obj, key, true);
  if (!s) return error_answer(400, s.error());
  return std::move(*s);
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

Answer library_error(const Error& e) {
  Answer a = error_answer(status_for(e), e);
  if (a.status == 503) a.retry_after_s = 1;
  return a;
}

Answer library_error(Error e, std::initializer_list<std::pair<const char*, const char*>> request_names) {
  for (const auto& [library, request] : request_names) {
    if (e.field == library) {
      e.field = request;
      break;
    }
  }
  return library_error(e);
}

}  // namespace han::gateway::http
