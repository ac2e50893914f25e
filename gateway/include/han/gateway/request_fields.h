// Top-level fields of a request body, read one way on every POST route: a closed set of keys (any other is
// 400 `unknown_field` naming it, so a misspelt optional field is not silently dropped) and bounded text
// (at most kMaxTextBytes, no control characters: episode text fields, ledger event ids).
#pragma once

#include <cstddef>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"

namespace han::gateway {

constexpr std::size_t kMaxTextBytes = 256;

/// `unknown_field` (field = the key) for the first key of the object `body` that is not in `known`.
Status only_known_fields(const nlohmann::json& body, const std::set<std::string>& known);

/// body[key] as text. Absent or null: `missing_field` when required, else "". Not a string, longer than
/// kMaxTextBytes, holding a control character, or empty when required: `invalid_field`. Field = key.
Result<std::string> text_field(const nlohmann::json& body, const std::string& key, bool required);

}  // namespace han::gateway
