// Recursive Length Prefix encoding (Ethereum yellow paper, appendix B), strict canonical decoding.
#pragma once

#include <variant>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/uint256.h"

namespace han::rlp {

/// A byte string or a list of items.
struct Item {
  std::variant<Bytes, std::vector<Item>> v;

  static Item bytes(Bytes b) { return {std::move(b)}; }
  static Item list(std::vector<Item> items) { return {std::move(items)}; }
  /// Big-endian without leading zeros; 0 is the empty string.
  static Item uint(const uint256& x);
  static Item bytes_of(ByteView b) { return bytes(Bytes(b.begin(), b.end())); }

  bool is_list() const { return v.index() == 1; }
  const Bytes& as_bytes() const { return std::get<0>(v); }             ///< Precondition: !is_list()
  const std::vector<Item>& as_list() const { return std::get<1>(v); }  ///< Precondition: is_list()
  bool operator==(const Item&) const = default;
};

Bytes encode(const Item& item);

/// Decodes exactly one item spanning all of `data`. Refuses non-canonical forms (a single byte < 0x80
/// wrapped, long forms for short lengths, lengths with leading zeros) and truncation: `invalid_rlp`.
Result<Item> decode(ByteView data);

/// An RLP integer: a byte string of at most 32 bytes without leading zeros (`invalid_rlp` naming `field`).
Result<uint256> to_uint(const Item& item, const std::string& field);

}  // namespace han::rlp
