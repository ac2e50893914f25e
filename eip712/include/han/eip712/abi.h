// Solidity ABI: types, strict encode/decode (static and dynamic types, tuples, arrays), function selectors,
// event topics and log decoding. Pure; errors name the value path (e.g. `args[1][0]`).
//
// Error codes: invalid_abi_type, abi_value_mismatch (value does not fit its type), out_of_range,
// invalid_length (bytesN), wrong_array_length, invalid_abi_data (truncated, bad offset, dirty padding),
// abi_event_mismatch (topic count or topic0).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>
#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::abi {

using Int = boost::multiprecision::cpp_int;

/// A Solidity ABI type. Arrays hold their element in components[0]; tuples their members.
struct AbiType {
  enum class Kind { kUint, kInt, kAddress, kBool, kFixedBytes, kBytes, kString, kArray, kTuple };
  Kind kind = Kind::kUint;
  unsigned size = 256;                ///< bits (uintN/intN) or bytes (bytesN)
  std::optional<std::size_t> length;  ///< kArray: fixed length, or nullopt for T[]
  std::vector<AbiType> components;
  std::vector<std::string> names;  ///< tuple member names when known (from JSON ABI)

  /// Canonical type text: "uint256", "(address,uint256)[]", "bytes32[3]". `uint`/`int` mean 256 bits.
  static Result<AbiType> parse(std::string_view text);
  /// A JSON ABI parameter {"type": "tuple[]", "components": [...]}.
  static Result<AbiType> from_json(const nlohmann::json& param);

  std::string canonical() const;
  bool is_dynamic() const;
  /// Encoded size in bytes of a static type (parse bounds it to 16 MiB). Precondition: !is_dynamic().
  std::size_t static_size() const;
};

/// A value for an AbiType: integers for uint/int, bool, Address, Bytes for bytes and bytesN, std::string,
/// and a list for arrays and tuples.
struct AbiValue {
  std::variant<Int, bool, Address, Bytes, std::string, std::vector<AbiValue>> v;

  static AbiValue integer(Int i) { return {std::move(i)}; }
  static AbiValue boolean(bool b) { return {b}; }
  static AbiValue address(Address a) { return {a}; }
  static AbiValue bytes(Bytes b) { return {std::move(b)}; }
  static AbiValue string(std::string s) { return {std::move(s)}; }
  static AbiValue list(std::vector<AbiValue> items) { return {std::move(items)}; }

  bool operator==(const AbiValue&) const = default;
};

/// Encodes `values` as the tuple of `types` (function arguments, return data, event data).
Result<Bytes> encode(const std::vector<AbiType>& types, const std::vector<AbiValue>& values);
/// Decodes strictly: offsets and lengths in bounds, padding zero, bool 0/1, integers within their type.
Result<std::vector<AbiValue>> decode(const std::vector<AbiType>& types, ByteView data);

/// First 4 bytes of keccak256(signature), e.g. selector("transfer(address,uint256)") = 0xa9059cbb.
std::array<std::uint8_t, 4> selector(std::string_view signature);

/// A function from its signature text ("transfer(address,uint256)") or a JSON ABI entry.
struct Function {
  std::string name;
  std::vector<AbiType> inputs;
  std::vector<AbiType> outputs;

  static Result<Function> parse_signature(std::string_view signature);
  static Result<Function> from_json(const nlohmann::json& entry);
  std::string signature() const;  ///< canonical "name(type,…)"
  std::array<std::uint8_t, 4> selector() const;
  /// selector ‖ encode(inputs, args).
  Result<Bytes> encode_call(const std::vector<AbiValue>& args) const;
  /// Decodes call data back to the arguments (checks the selector).
  Result<std::vector<AbiValue>> decode_call(ByteView calldata) const;
  Result<std::vector<AbiValue>> decode_output(ByteView data) const;
};

struct EventParam {
  AbiType type;
  bool indexed = false;
  std::string name;
};

/// An event; decode() turns a log's topics and data into the parameters in declaration order. An indexed
/// parameter of a dynamic type (string, bytes, arrays, tuples) is only its keccak256 hash: it decodes to
/// the 32-byte hash as Bytes.
struct Event {
  std::string name;
  std::vector<EventParam> params;
  bool anonymous = false;

  static Result<Event> from_json(const nlohmann::json& entry);
  std::string signature() const;
  Bytes32 topic0() const;  ///< keccak256(signature)
  Result<std::vector<AbiValue>> decode(const std::vector<Bytes32>& topics, ByteView data) const;
};

}  // namespace han::abi
