// Request bodies and query values, read strictly: every failure is an Answer naming the field.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"
#include "han/eip712/uint256.h"
#include "han/gateway/answer.h"
#include "request.h"

namespace han::gateway::http {

/// A value, or the 4xx answer that refuses the request.
template <typename T>
using Got = std::variant<T, Answer>;

template <typename T>
const Answer* refusal(const Got<T>& g) {
  return std::get_if<Answer>(&g);
}

/// The body as a JSON object (`invalid_json` 400, field "body").
Got<nlohmann::json> json_object_body(const Request& req);
/// The same, its keys all in `known`: any other is `unknown_field` 400 naming it (request_fields.h, as
/// POST /v1/episodes refuses one), so a misspelt optional field is refused, not dropped.
Got<nlohmann::json> json_object_body(const Request& req, const std::set<std::string>& known);

/// Typed fields of a JSON object; `missing_field` / `invalid_field` 400 naming the key.
Got<std::string> string_field(const nlohmann::json& obj, const std::string& key);
Got<std::uint64_t> u64_field(const nlohmann::json& obj, const std::string& key);  ///< a number or a decimal string
Got<Address> address_field(const nlohmann::json& obj, const std::string& key);
Got<uint256> amount_field(const nlohmann::json& obj, const std::string& key);    ///< a decimal string (wei)
/// Required text bounded as the episode's text fields are (request_fields.h: ≤ kMaxTextBytes, no control
/// characters, not empty).
Got<std::string> text_field(const nlohmann::json& obj, const std::string& key);

/// A query parameter as u64; absent → `fallback` (nullopt: required).
Got<std::uint64_t> u64_query(const Request& req, const std::string& key, std::optional<std::uint64_t> fallback);
/// A path segment as an address (field = the segment's name).
Got<Address> address_param(const Request& req, const std::string& key);

/// error_answer(status_for(e), e) (pipeline.h's one table of codes), with Retry-After on 503.
Answer library_error(const Error& e);
/// The same, the library's field name replaced by the request's where `request_names` pairs them
/// ({library field, request field}: the registry names its own struct's fields, the answer the client's).
Answer library_error(Error e, std::initializer_list<std::pair<const char*, const char*>> request_names);

}  // namespace han::gateway::http
