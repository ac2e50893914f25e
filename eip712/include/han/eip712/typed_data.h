// Generic EIP-712 encoder over eth_signTypedData_v4 JSON documents
// ({"types":…, "primaryType":…, "domain":…, "message":…}).
//
// Strict: unknown or missing fields, unused or undefined types, wrong fixed-array lengths, out-of-range
// integers and malformed bytes are errors whose `field` names the path (e.g. `message.physics.trackedMs`).
#pragma once

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::eip712 {

/// The three hashes a wallet shows for a typed-data document.
struct TypedDataHashes {
  Bytes32 domain_separator;  ///< hashStruct("EIP712Domain", domain)
  Bytes32 struct_hash;       ///< hashStruct(primaryType, message)
  Bytes32 digest;            ///< keccak256(0x1901 ‖ domainSeparator ‖ structHash)
};

/// Hashes a whole eth_signTypedData_v4 document.
Result<TypedDataHashes> hash_typed_data(const nlohmann::json& document);

/// encodeType(primaryType) with all referenced types appended in sorted order, from a `types` object.
Result<std::string> encode_type(const nlohmann::json& types, const std::string& primary_type);

/// hashStruct(type, value) for the given `types` object; `path` prefixes error fields.
Result<Bytes32> hash_struct(const nlohmann::json& types, const std::string& type, const nlohmann::json& value,
                            const std::string& path = "message");

}  // namespace han::eip712
