// Internal: strict JSON → 32-byte word encoders for the EIP-712 atomic types, shared by typed_data.cpp
// and oracle_types.cpp. Not part of the public API.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <boost/multiprecision/cpp_int.hpp>
#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::eip712::detail {

using BigInt = boost::multiprecision::cpp_int;

/// The atomic (non-struct, non-array) EIP-712 types.
enum class AtomicKind { kBool, kAddress, kString, kBytes, kFixedBytes, kUint, kInt };

struct AtomicType {
  AtomicKind kind;
  unsigned size = 0;  ///< bits for uintN/intN, bytes for bytesN
};

/// Parses `bool`, `address`, `string`, `bytes`, `bytes1`…`bytes32`, `uint8`…`uint256`, `int8`…`int256`.
/// Bare `uint`/`int` and sizes with leading zeros are not atomic types here (they change the type hash).
std::optional<AtomicType> parse_atomic(std::string_view type);

/// An integer given as a JSON number (integral, |v| ≤ 2^53−1, as JavaScript can hold it exactly) or as a
/// decimal or 0x-hex string with an optional leading '-' (the forms ethers' getBigInt accepts).
Result<BigInt> parse_integer(const nlohmann::json& value, const std::string& path);

/// Checks the range of a uintN/intN value (`out_of_range`).
Status check_integer_range(const BigInt& v, unsigned bits, bool is_signed, const std::string& path);

/// Two's-complement 256-bit big-endian word.
Bytes32 integer_word(const BigInt& v);

/// Encodes one atomic value to its 32-byte EIP-712 word (dynamic types are hashed).
Result<Bytes32> encode_atomic(const AtomicType& type, const nlohmann::json& value, const std::string& path);

/// A uintN value as a C++ unsigned integer (for the SPEC §3 structs).
Result<std::uint64_t> parse_uint_field(const nlohmann::json& value, unsigned bits, const std::string& path);

/// Strict 0x-hex string of exactly `size` bytes, errors naming `path`.
Result<Bytes> parse_fixed_bytes(const nlohmann::json& value, std::size_t size, const std::string& path);

/// An address given as a JSON string (EIP-55 checked when mixed case).
Result<Address> parse_address_field(const nlohmann::json& value, const std::string& path);

/// JSON for a uint: a number when JavaScript holds it exactly (≤ 2^53−1), else a decimal string.
nlohmann::json uint_json(const BigInt& v);

}  // namespace han::eip712::detail
