// Ethereum V3 keystore (scrypt + AES-128-CTR, MAC = keccak256(dk[16:32] ‖ ciphertext)), geth/ethers compatible.
// Pure: JSON in, JSON out; the caller does the file I/O (and enforces mode 0600).
#pragma once

#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "han/eip712/secp256k1.h"

namespace han::eip712 {

struct ScryptParams {
  std::uint64_t n = 262144;  ///< geth's "standard" cost; tests use small N
  std::uint32_t r = 8;
  std::uint32_t p = 1;
};

/// Decrypts a keystore (reads `crypto` or `Crypto`). Wrong password: `wrong_password` (MAC mismatch);
/// malformed JSON fields: `invalid_keystore` naming the field. Never puts the password or key in errors.
Result<PrivateKey> decrypt_keystore(const nlohmann::json& keystore, std::string_view password);

/// Encrypts with fresh random salt/iv/uuid; writes `crypto`, version 3, lower-case address without 0x.
nlohmann::json encrypt_keystore(const PrivateKey& key, std::string_view password, const ScryptParams& params = {});

}  // namespace han::eip712
