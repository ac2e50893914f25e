// What an endpoint answers: an HTTP status and a JSON body. Errors are `{error, detail, field}` (SPEC §2
// step 1); the HTTP layer sends an Answer as is and never invents bodies of its own.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"

namespace han::gateway {

struct Answer {
  int status = 200;
  nlohmann::json body = nlohmann::json::object();
  std::optional<unsigned> retry_after_s;  ///< sent as `Retry-After` (429/503)
  std::optional<std::string> allow = std::nullopt;  ///< sent as `Allow` (405: the methods the path serves)
};

/// `{error, detail, field}` with `status`.
inline Answer error_answer(int status, std::string error, std::string detail, std::string field = {}) {
  return Answer{status, {{"error", std::move(error)}, {"detail", std::move(detail)}, {"field", std::move(field)}}, {}};
}
/// A library Error as an Answer with `status`.
inline Answer error_answer(int status, const Error& e) { return error_answer(status, e.code, e.detail, e.field); }

}  // namespace han::gateway
