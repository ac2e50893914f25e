#include "han/eip712/uint256.h"

namespace han {

Result<uint256> parse_uint256_decimal(std::string_view text) {
  if (text.empty()) return make_error("invalid_uint256", "empty decimal string");
  if (text.size() > 1 && text[0] == '0') return make_error("invalid_uint256", "leading zeros are not allowed");
  boost::multiprecision::cpp_int v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return make_error("invalid_uint256", "decimal string has a non-digit");
    v = v * 10 + (c - '0');
    if (v > std::numeric_limits<uint256>::max()) return make_error("uint256_overflow", "value exceeds 2^256-1");
  }
  return static_cast<uint256>(v);
}

std::string to_decimal(const uint256& v) { return v.str(); }

Bytes32 to_be32(const uint256& v) {
  Bytes32 out;
  uint256 x = v;
  for (int i = 31; i >= 0; --i) {
    out.bytes[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(x & 0xff);
    x >>= 8;
  }
  return out;
}

uint256 from_be(ByteView be) {
  uint256 v = 0;
  for (std::uint8_t b : be) v = (v << 8) | b;
  return v;
}

}  // namespace han
