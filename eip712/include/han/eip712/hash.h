// Hash functions: Keccak-256 (Crypto++; OpenSSL 3.0 has none), SHA-256 and HMAC-SHA-256 (OpenSSL).
#pragma once

#include <string_view>

#include "han/eip712/bytes.h"

namespace han {

/// Ethereum's Keccak-256 (original padding, not NIST SHA3-256).
Bytes32 keccak256(ByteView data);
inline Bytes32 keccak256(std::string_view s) {
  return keccak256(ByteView(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
}

Bytes32 sha256(ByteView data);
Bytes32 hmac_sha256(ByteView key, ByteView data);

}  // namespace han
