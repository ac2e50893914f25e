// Request bodies and query values, read strictly: every failure is an Answer naming the field.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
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

/// Typed fields of a JSON object; `missing_field` / `invalid_field` 400 naming the key.
Got<std::string> string_field(const nlohmann::json& obj, const std::string& key);
Got<std::uint64_t> u64_field(const nlohmann::json& obj, const std::string& key);  ///< a number or a decimal string
Got<Address> address_field(const nlohmann::json& obj, const std::string& key);
Got<uint256> amount_field(const nlohmann::json& obj, const std::string& key);    ///< a decimal string (wei)

/// A query parameter as u64; absent → `fallback` (nullopt: required).
Got<std::uint64_t> u64_query(const Request& req, const std::string& key, std::optional<std::uint64_t> fallback);
/// A path segment as an address (field = the segment's name).
Got<Address> address_param(const Request& req, const std::string& key);

/// The HTTP status of a library error, by its stable code (state conflicts 409, auth 401/403, storage 503/500).
int status_for(const Error& e);
/// error_answer(status_for(e), e).
Answer library_error(const Error& e);

}  // namespace han::gateway::http
