// uint256 amounts (wei, token units) via Boost.Multiprecision, with strict decimal and big-endian codecs.
#pragma once

#include <string>
#include <string_view>

#include <boost/multiprecision/cpp_int.hpp>

#include "han/eip712/bytes.h"

namespace han {

/// Unsigned 256-bit integer. Arithmetic wraps; ledger code checks for overflow before it can happen.
using uint256 = boost::multiprecision::uint256_t;

/// Parses a decimal string (no sign, no leading '+', no whitespace; "0" allowed, leading zeros refused).
/// Fails with `invalid_uint256` or `uint256_overflow`.
Result<uint256> parse_uint256_decimal(std::string_view text);

std::string to_decimal(const uint256& v);

/// 32-byte big-endian encoding (ABI word).
Bytes32 to_be32(const uint256& v);
uint256 from_be(ByteView be);  ///< Precondition: be.size() <= 32.

}  // namespace han
