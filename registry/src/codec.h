// Internal: how values are stored in columns (uint256 as decimal TEXT, signature lists as 65·k bytes).
#pragma once

#include <string>
#include <vector>

#include "han/eip712/secp256k1.h"
#include "han/eip712/uint256.h"
#include "db.h"

namespace han::registry {

/// A stored uint256; a column that does not parse is db_corrupt (the ledgers never write such a value).
uint256 u256_col(const sql::Stmt& st, int col);

Bytes encode_signatures(const std::vector<Signature>& sigs);
std::vector<Signature> signatures_col(const sql::Stmt& st, int col);

/// a + b, or nullopt when the sum would exceed 2^256 − 1.
std::optional<uint256> checked_add(const uint256& a, const uint256& b);

/// A JSON array of strings, for reasons/flags columns.
std::string json_strings(const std::vector<std::string>& items);

}  // namespace han::registry
