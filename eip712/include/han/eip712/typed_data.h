// Generic EIP-712 encoder over eth_signTypedData_v4 JSON documents
// ({"types":…, "primaryType":…, "domain":…, "message":…}).
//
// Strict: unknown or missing fields, unused or undefined types, wrong fixed-array lengths, out-of-range
// integers and malformed bytes are errors whose `field` names the path (e.g. `message.physics.trackedMs`).
//
// Error codes: invalid_typed_data (document shape), invalid_type (malformed type or field definition; an
// EIP712Domain other than a subset of name, version, chainId, verifyingContract, salt in that order),
// unknown_type, unused_type, unknown_field, missing_field, invalid_value (wrong JSON kind, malformed number),
// out_of_range (intN/uintN), invalid_length (bytesN), wrong_array_length (T[n]), invalid_hex,
// invalid_address, invalid_address_checksum, too_deep.
//
// Values: integers as JSON numbers (integral, |v| ≤ 2^53−1) or decimal / 0x-hex strings with an optional
// '-'; bool only as true/false; address, bytes and bytesN as 0x-hex strings. When `types` has no
// EIP712Domain it is derived from the domain's keys, as ethers and viem do.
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

/// keccak256(0x19 ‖ 0x01 ‖ domainSeparator ‖ structHash).
Bytes32 eip712_digest(const Bytes32& domain_separator, const Bytes32& struct_hash);

/// encodeType(primaryType) with all referenced types appended in sorted order, from a `types` object.
Result<std::string> encode_type(const nlohmann::json& types, const std::string& primary_type);

/// hashStruct(type, value) for the given `types` object; `path` prefixes error fields.
Result<Bytes32> hash_struct(const nlohmann::json& types, const std::string& type, const nlohmann::json& value,
                            const std::string& path = "message");

}  // namespace han::eip712
