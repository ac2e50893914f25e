// Internal: the keystore's primitives over OpenSSL (scrypt, PBKDF2-HMAC-SHA256, AES-128-CTR) and a buffer
// that wipes itself, for derived keys and plaintext.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/keystore.h"

namespace han::eip712::detail {

/// Bytes wiped on destruction (derived keys, decrypted secrets). Move-only.
class WipedBytes {
 public:
  explicit WipedBytes(std::size_t n) : b_(n) {}
  WipedBytes(WipedBytes&&) = default;
  WipedBytes& operator=(WipedBytes&&) = delete;
  WipedBytes(const WipedBytes&) = delete;
  WipedBytes& operator=(const WipedBytes&) = delete;
  ~WipedBytes();

  std::uint8_t* data() { return b_.data(); }
  const std::uint8_t* data() const { return b_.data(); }
  std::size_t size() const { return b_.size(); }
  ByteView view() const { return b_; }
  ByteView sub(std::size_t off, std::size_t n) const { return ByteView(b_).subspan(off, n); }

 private:
  std::vector<std::uint8_t> b_;
};

/// scrypt; false when OpenSSL refuses the parameters.
bool scrypt(std::string_view password, ByteView salt, const ScryptParams& params, WipedBytes& out);
/// PBKDF2-HMAC-SHA256 (geth's alternative KDF); false on failure.
bool pbkdf2_sha256(std::string_view password, ByteView salt, std::uint32_t iterations, WipedBytes& out);
/// AES-128-CTR (encryption and decryption are the same operation). Precondition: key 16, iv 16 bytes.
void aes128_ctr(ByteView key, ByteView iv, ByteView in, std::uint8_t* out);
/// Fills `out` from the OS CSPRNG.
void random_bytes(std::uint8_t* out, std::size_t n);

}  // namespace han::eip712::detail
