#include "han/eip712/hash.h"

#include <crypto++/keccak.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>

#include <stdexcept>

namespace han {

Bytes32 keccak256(ByteView data) {
  CryptoPP::Keccak_256 h;
  h.Update(data.data(), data.size());
  Bytes32 out;
  h.Final(out.bytes.data());
  return out;
}

Bytes32 sha256(ByteView data) {
  Bytes32 out;
  unsigned int len = 0;
  if (EVP_Digest(data.data(), data.size(), out.bytes.data(), &len, EVP_sha256(), nullptr) != 1 || len != 32)
    throw std::runtime_error("OpenSSL SHA-256 failed");
  return out;
}

Bytes32 hmac_sha256(ByteView key, ByteView data) {
  Bytes32 out;
  unsigned int len = 0;
  if (HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()), data.data(), data.size(), out.bytes.data(),
           &len) == nullptr ||
      len != 32)
    throw std::runtime_error("OpenSSL HMAC-SHA-256 failed");
  return out;
}

}  // namespace han
