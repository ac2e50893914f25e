#include "han/eip712/secp256k1.h"

#include <openssl/crypto.h>
#include <openssl/rand.h>
#include <secp256k1.h>
#include <secp256k1_recovery.h>

#include <ostream>
#include <stdexcept>

#include "han/eip712/hash.h"

namespace han {
namespace {

// One signing context for the process, randomised once (side-channel blinding) and read-only afterwards,
// which libsecp256k1 documents as safe to share between threads.
const secp256k1_context* signing_context() {
  static const secp256k1_context* ctx = [] {
    secp256k1_context* c = secp256k1_context_create(SECP256K1_CONTEXT_NONE);
    std::array<std::uint8_t, 32> seed{};
    if (RAND_bytes(seed.data(), static_cast<int>(seed.size())) != 1 || !secp256k1_context_randomize(c, seed.data()))
      throw std::runtime_error("cannot seed the secp256k1 context");
    secure_wipe(seed.data(), seed.size());
    return c;
  }();
  return ctx;
}

// s must be ≤ n/2 (EIP-2): compare big-endian s against half the group order.
constexpr std::array<std::uint8_t, 32> kHalfOrder = {
    0x7f, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
    0x5d, 0x57, 0x6e, 0x73, 0x57, 0xa4, 0x50, 0x1d, 0xdf, 0xe9, 0x2f, 0x46, 0x68, 0x1b, 0x20, 0xa0};

bool is_high_s(const std::uint8_t* s) {
  for (std::size_t i = 0; i < 32; ++i) {
    if (s[i] != kHalfOrder[i]) return s[i] > kHalfOrder[i];
  }
  return false;
}

Address address_of_pubkey(const secp256k1_pubkey& pub) {
  std::array<std::uint8_t, 65> ser{};
  std::size_t len = ser.size();
  secp256k1_ec_pubkey_serialize(secp256k1_context_static, ser.data(), &len, &pub, SECP256K1_EC_UNCOMPRESSED);
  Bytes32 h = keccak256(ByteView(ser.data() + 1, 64));
  return Address::from_span(ByteView(h.bytes.data() + 12, 20));
}

}  // namespace

void secure_wipe(void* p, std::size_t n) { OPENSSL_cleanse(p, n); }

Result<PrivateKey> PrivateKey::from_bytes(ByteView secret32) {
  if (secret32.size() != 32 || !secp256k1_ec_seckey_verify(secp256k1_context_static, secret32.data()))
    return make_error("invalid_private_key", "private key must be 32 bytes with 0 < k < n");
  PrivateKey k;
  std::copy(secret32.begin(), secret32.end(), k.secret_.begin());
  return k;
}

PrivateKey PrivateKey::generate() {
  PrivateKey k;
  do {
    if (RAND_bytes(k.secret_.data(), static_cast<int>(k.secret_.size())) != 1)
      throw std::runtime_error("OS random generator failed");
  } while (!secp256k1_ec_seckey_verify(secp256k1_context_static, k.secret_.data()));
  return k;
}

PrivateKey::PrivateKey(PrivateKey&& other) noexcept : secret_(other.secret_) {
  secure_wipe(other.secret_.data(), other.secret_.size());
}

PrivateKey& PrivateKey::operator=(PrivateKey&& other) noexcept {
  if (this != &other) {
    secret_ = other.secret_;
    secure_wipe(other.secret_.data(), other.secret_.size());
  }
  return *this;
}

PrivateKey::~PrivateKey() { secure_wipe(secret_.data(), secret_.size()); }

Address PrivateKey::address() const {
  secp256k1_pubkey pub;
  if (!secp256k1_ec_pubkey_create(signing_context(), &pub, secret_.data()))
    throw std::logic_error("validated private key rejected by libsecp256k1");
  return address_of_pubkey(pub);
}

std::ostream& operator<<(std::ostream& os, const PrivateKey&) { return os << "<redacted>"; }

Result<Signature> Signature::from_hex(std::string_view hex) {
  auto bytes = from_hex_exact(hex, 65);
  if (!bytes) return make_error("invalid_signature", "signature must be 0x followed by 130 hex digits");
  Signature s;
  std::copy(bytes->begin(), bytes->end(), s.bytes.begin());
  return s;
}

Signature sign_digest(const PrivateKey& key, const Bytes32& digest) {
  secp256k1_ecdsa_recoverable_signature rsig;
  // nonce function null = RFC 6979; libsecp256k1 always produces low-s.
  if (!secp256k1_ecdsa_sign_recoverable(signing_context(), &rsig, digest.bytes.data(), key.secret_bytes().data(),
                                        nullptr, nullptr))
    throw std::logic_error("secp256k1 signing failed on a validated key");
  Signature out;
  int recid = 0;
  secp256k1_ecdsa_recoverable_signature_serialize_compact(secp256k1_context_static, out.bytes.data(), &recid, &rsig);
  out.bytes[64] = static_cast<std::uint8_t>(27 + recid);
  return out;
}

Result<Address> recover_signer(const Bytes32& digest, const Signature& sig) {
  std::uint8_t v = sig.bytes[64];
  if (v != 27 && v != 28) return make_error("invalid_signature", "v must be 27 or 28");
  if (is_high_s(sig.bytes.data() + 32)) return make_error("invalid_signature", "high-s signature (EIP-2)");
  secp256k1_ecdsa_recoverable_signature rsig;
  if (!secp256k1_ecdsa_recoverable_signature_parse_compact(secp256k1_context_static, &rsig, sig.bytes.data(), v - 27))
    return make_error("invalid_signature", "r or s out of range");
  secp256k1_pubkey pub;
  if (!secp256k1_ecdsa_recover(secp256k1_context_static, &pub, &rsig, digest.bytes.data()))
    return make_error("invalid_signature", "signature recovers no public key");
  return address_of_pubkey(pub);
}

}  // namespace han
