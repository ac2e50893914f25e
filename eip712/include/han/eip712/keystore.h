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

/// n a power of two ≥ 2, r and p positive, at most 1 GiB of scrypt memory and total work n·r·p ≤ 2^24
/// (8× geth's standard 2^18·8·1); else `invalid_scrypt_params`, before any work is done.
Status check_scrypt_params(const ScryptParams& params);

/// Decrypts a keystore (reads `crypto` or `Crypto`; kdf scrypt or pbkdf2/hmac-sha256; hex with or without
/// 0x). Wrong password: `wrong_password` (MAC mismatch); malformed fields, costly KDF parameters (the scrypt
/// caps above, a pbkdf2 count above 2^21) or an
/// `address` that does not match the key: `invalid_keystore` naming the field; another cipher or kdf:
/// `unsupported_keystore`. The password is used as its UTF-8 bytes (ethers NFKC-normalises first: use ASCII
/// or NFKC passwords for files shared with ethers). Never puts the password or key in errors.
Result<PrivateKey> decrypt_keystore(const nlohmann::json& keystore, std::string_view password);

/// Encrypts with fresh random salt/iv/uuid; writes `crypto`, version 3, lower-case address without 0x.
/// Precondition: check_scrypt_params(params) passes (else std::invalid_argument).
nlohmann::json encrypt_keystore(const PrivateKey& key, std::string_view password, const ScryptParams& params = {});

}  // namespace han::eip712
