// Byte strings and fixed-size Ethereum value types: Bytes, Bytes32, Address, and strict hex helpers.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "han/eip712/result.h"

namespace han {

using Bytes = std::vector<std::uint8_t>;
using ByteView = std::span<const std::uint8_t>;

/// Lower-case hex with a `0x` prefix.
std::string to_hex(ByteView bytes);

/// Parses `0x`-prefixed hex (digits in either case; the prefix lower-case only, as viem and eth-sig-util
/// require). Rejects a missing or `0X` prefix, odd length and non-hex digits (`invalid_hex`).
Result<Bytes> from_hex(std::string_view hex);

/// Like from_hex, and the decoded length must be exactly `size` bytes.
Result<Bytes> from_hex_exact(std::string_view hex, std::size_t size);

/// A fixed 32-byte value (hashes, bytes32 fields). Always initialised (zero).
struct Bytes32 {
  std::array<std::uint8_t, 32> bytes{};

  static Result<Bytes32> from_hex(std::string_view hex);
  static Bytes32 from_span(ByteView b);  ///< Precondition: b.size() == 32.
  std::string hex() const { return to_hex(bytes); }
  ByteView view() const { return bytes; }
  bool is_zero() const;
  auto operator<=>(const Bytes32&) const = default;
};

/// A 20-byte Ethereum address. Prints EIP-55 checksummed.
struct Address {
  std::array<std::uint8_t, 20> bytes{};

  /// Accepts all-lower or all-upper hex, or mixed case only when the EIP-55 checksum is right.
  static Result<Address> parse(std::string_view text);
  static Address from_span(ByteView b);  ///< Precondition: b.size() == 20.
  /// EIP-55 mixed-case checksum form.
  std::string checksummed() const;
  ByteView view() const { return bytes; }
  bool is_zero() const;
  auto operator<=>(const Address&) const = default;
};

/// Concatenation helper used by the encoders.
inline void append(Bytes& out, ByteView b) { out.insert(out.end(), b.begin(), b.end()); }

}  // namespace han
