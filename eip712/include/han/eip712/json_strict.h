// Strict, bounded JSON parsing for documents that come from outside (typed data, keystores, proofs).
//
// RFC 8259 only (no comments, no trailing commas), plus: duplicate object keys are refused (nlohmann would
// keep the last one silently, so two readers could see different documents), input size, nesting depth and
// the number of values are bounded, and numbers beyond a double's range (1e999) are refused. Errors never
// quote the input's bytes: a password file passed by mistake must not appear on a terminal or in a log.
//
// Error codes (Error::field): invalid_json ("byte N"), json_duplicate_key (the key's path, e.g.
// "message.a"), json_too_large, json_too_deep, json_too_many_values (field "").
#pragma once

#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

#include "han/eip712/result.h"

namespace han::eip712 {

struct JsonLimits {
  std::size_t max_bytes = 1u << 20;     ///< 1 MiB: far above any real typed-data document or keystore
  std::size_t max_depth = 64;           ///< objects and arrays nested at most this deep
  std::size_t max_values = 1u << 18;    ///< scalars, objects and arrays together
};

/// Parses `text` under `limits`; see the file comment for the errors.
Result<nlohmann::json> parse_json_strict(std::string_view text, const JsonLimits& limits = {});

/// Another program's answer (a co-signer's, an RPC node's, a gateway's) read strictly at any size (its
/// reader bounds that), nesting ≤ 64: a discarded value when it does not read, the shape of nlohmann's
/// `parse(text, nullptr, false)`. Why: nlohmann copies, compares and dumps recursively, so an answer nested
/// 100 000 deep (200 KB) overflows the stack of whoever copies or prints it.
nlohmann::json parse_peer_json(std::string_view text);

}  // namespace han::eip712
