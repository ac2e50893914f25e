#include "keystore_crypto.h"

#include <openssl/evp.h>
#include <openssl/rand.h>

#include <memory>
#include <stdexcept>

#include "han/eip712/random.h"
#include "han/eip712/secp256k1.h"

namespace han::eip712::detail {

WipedBytes::~WipedBytes() { secure_wipe(b_.data(), b_.size()); }

bool scrypt(std::string_view password, ByteView salt, const ScryptParams& params, WipedBytes& out) {
  // scrypt needs 128·r·N bytes for V plus 128·r·p for B; leave headroom over OpenSSL's own estimate.
  std::uint64_t maxmem = 128ULL * params.r * (params.n + params.p + 2) + (1ULL << 20);
  return EVP_PBE_scrypt(password.data(), password.size(), salt.data(), salt.size(), params.n, params.r, params.p,
                        maxmem, out.data(), out.size()) == 1;
}

bool pbkdf2_sha256(std::string_view password, ByteView salt, std::uint32_t iterations, WipedBytes& out) {
  return PKCS5_PBKDF2_HMAC(password.data(), static_cast<int>(password.size()), salt.data(),
                           static_cast<int>(salt.size()), static_cast<int>(iterations), EVP_sha256(),
                           static_cast<int>(out.size()), out.data()) == 1;
}

void aes128_ctr(ByteView key, ByteView iv, ByteView in, std::uint8_t* out) {
  std::unique_ptr<EVP_CIPHER_CTX, decltype(&EVP_CIPHER_CTX_free)> ctx(EVP_CIPHER_CTX_new(), EVP_CIPHER_CTX_free);
  int len = 0;
  int tail = 0;
  if (!ctx || EVP_EncryptInit_ex(ctx.get(), EVP_aes_128_ctr(), nullptr, key.data(), iv.data()) != 1 ||
      EVP_EncryptUpdate(ctx.get(), out, &len, in.data(), static_cast<int>(in.size())) != 1 ||
      EVP_EncryptFinal_ex(ctx.get(), out + len, &tail) != 1)
    throw std::runtime_error("OpenSSL AES-128-CTR failed");
}

void random_bytes(std::uint8_t* out, std::size_t n) { han::random_bytes(std::span<std::uint8_t>(out, n)); }

}  // namespace han::eip712::detail

namespace han {

void random_bytes(std::span<std::uint8_t> out) {
  if (RAND_bytes(out.data(), static_cast<int>(out.size())) != 1) throw std::runtime_error("OS random generator failed");
}

}  // namespace han
