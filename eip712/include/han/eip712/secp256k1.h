// secp256k1 keys and recoverable ECDSA signatures, over libsecp256k1.
//
// Signing is RFC 6979 deterministic and always low-s (EIP-2); signatures are 65 bytes r‖s‖v with v 27/28.
// Private keys live in PrivateKey, which wipes itself and never prints.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>

#include "han/eip712/bytes.h"

namespace han {

/// A secp256k1 secret key. Move-only; the bytes are wiped on destruction. operator<< prints `<redacted>`.
class PrivateKey {
 public:
  /// Fails (`invalid_private_key`) unless 0 < k < n.
  static Result<PrivateKey> from_bytes(ByteView secret32);
  /// 32 bytes from the OS CSPRNG (OpenSSL RAND_bytes), retried until valid.
  static PrivateKey generate();

  PrivateKey(PrivateKey&& other) noexcept;
  PrivateKey& operator=(PrivateKey&& other) noexcept;
  PrivateKey(const PrivateKey&) = delete;
  PrivateKey& operator=(const PrivateKey&) = delete;
  ~PrivateKey();

  /// The Ethereum address: keccak256(uncompressed pubkey without prefix)[12:].
  Address address() const;
  /// Raw secret, for the keystore writer only. Callers must not log or copy it further.
  ByteView secret_bytes() const { return secret_; }

 private:
  PrivateKey() = default;
  std::array<std::uint8_t, 32> secret_{};
};

std::ostream& operator<<(std::ostream& os, const PrivateKey&);

/// 65-byte r‖s‖v signature, v ∈ {27, 28}.
struct Signature {
  std::array<std::uint8_t, 65> bytes{};

  /// Parses 0x-hex of exactly 65 bytes (no semantic checks; recover_signer does those).
  static Result<Signature> from_hex(std::string_view hex);
  std::string hex() const { return to_hex(bytes); }
  auto operator<=>(const Signature&) const = default;
};

/// Signs a 32-byte digest (no further hashing). Deterministic (RFC 6979), low-s, v = 27 + recid.
Signature sign_digest(const PrivateKey& key, const Bytes32& digest);

/// Recovers the signer of `digest`. Refuses (`invalid_signature`) high-s, v ∉ {27, 28}, r or s out of
/// range, and signatures that recover no key.
Result<Address> recover_signer(const Bytes32& digest, const Signature& sig);

/// Wipes memory in a way the optimiser may not remove.
void secure_wipe(void* p, std::size_t n);

}  // namespace han
