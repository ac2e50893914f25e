#include "han/eip712/keystore.h"

#include <openssl/crypto.h>

#include "han/eip712/hash.h"
#include "keystore_crypto.h"

namespace han::eip712 {
namespace {

using detail::WipedBytes;
using nlohmann::json;

constexpr std::uint64_t kMaxScryptMemory = 1ULL << 30;  // refuse files that would need more than 1 GiB
// CPU: scrypt's work is proportional to n·r·p. geth's standard cost is 2^18·8·1 = 2^21 (about 1 s); allow 8×
// that and no more, so that a hostile file (n = 2^17, r = 8, p = 2^17 needs hours) is refused at once.
constexpr std::uint64_t kMaxScryptWork = 1ULL << 24;
// pbkdf2-hmac-sha256: geth and ethers write c = 262144; allow 8× that (a few seconds at most).
constexpr std::uint64_t kMaxPbkdf2Iterations = 1ULL << 21;

Error bad(const std::string& field, const std::string& detail) { return make_error("invalid_keystore", detail, field); }

// Keystores write hex without 0x; ethers and geth accept it either way.
Result<Bytes> hex_at(const json& obj, const char* key, const std::string& path, std::size_t size = 0) {
  if (!obj.contains(key) || !obj[key].is_string()) return bad(path + "." + key, "expected a hex string");
  std::string text = obj[key].get<std::string>();
  if (!text.starts_with("0x") && !text.starts_with("0X")) text = "0x" + text;
  auto bytes = from_hex(text);
  if (!bytes || (size != 0 && bytes->size() != size))
    return bad(path + "." + key, size ? "expected " + std::to_string(size) + " bytes of hex" : "malformed hex");
  return bytes;
}

Result<std::uint64_t> uint_at(const json& obj, const char* key, const std::string& path) {
  // Parsed JSON holds non-negative integers as unsigned; built JSON may hold them as signed.
  if (!obj.contains(key) || !obj[key].is_number_integer() || (!obj[key].is_number_unsigned() && obj[key] < 0))
    return bad(path + "." + key, "expected a non-negative integer");
  return obj[key].get<std::uint64_t>();
}

const json* crypto_section(const json& ks) {
  for (const char* key : {"crypto", "Crypto"})  // geth wrote `Crypto` in early versions
    if (ks.contains(key) && ks[key].is_object()) return &ks[key];
  return nullptr;
}

// Derives the 32-byte key from the file's kdf section.
Result<WipedBytes> derive_key(const json& crypto, std::string_view password) {
  if (!crypto.contains("kdf") || !crypto["kdf"].is_string()) return bad("crypto.kdf", "missing kdf");
  if (!crypto.contains("kdfparams") || !crypto["kdfparams"].is_object())
    return bad("crypto.kdfparams", "missing kdfparams");
  const json& kp = crypto["kdfparams"];
  const std::string at = "crypto.kdfparams";
  auto salt = hex_at(kp, "salt", at);
  auto dklen = uint_at(kp, "dklen", at);
  if (!salt) return salt.error();
  if (!dklen) return dklen.error();
  if (*dklen != 32) return bad(at + ".dklen", "dklen must be 32");
  WipedBytes dk(32);
  const std::string kdf = crypto["kdf"].get<std::string>();
  if (kdf == "scrypt") {
    auto n = uint_at(kp, "n", at);
    auto r = uint_at(kp, "r", at);
    auto p = uint_at(kp, "p", at);
    if (!n) return n.error();
    if (!r) return r.error();
    if (!p) return p.error();
    if (*r > 0xffffffffULL || *p > 0xffffffffULL) return bad(at, "scrypt r or p too large");
    ScryptParams params{*n, static_cast<std::uint32_t>(*r), static_cast<std::uint32_t>(*p)};
    if (auto st = check_scrypt_params(params); !st) return bad(at, st.error().detail);
    if (!detail::scrypt(password, *salt, params, dk)) return bad(at, "scrypt refused the parameters");
    return dk;
  }
  if (kdf == "pbkdf2") {
    auto c = uint_at(kp, "c", at);
    if (!c) return c.error();
    if (*c == 0 || *c > kMaxPbkdf2Iterations) return bad(at + ".c", "pbkdf2 iteration count must be in [1, " + std::to_string(kMaxPbkdf2Iterations) + "]");
    if (!kp.contains("prf") || kp["prf"] != "hmac-sha256") return bad(at + ".prf", "only hmac-sha256 is supported");
    if (!detail::pbkdf2_sha256(password, *salt, static_cast<std::uint32_t>(*c), dk)) return bad(at, "pbkdf2 failed");
    return dk;
  }
  return make_error("unsupported_keystore", "kdf must be scrypt or pbkdf2", "crypto.kdf");
}

Bytes32 mac_of(const WipedBytes& dk, ByteView ciphertext) {
  Bytes buf;
  buf.reserve(16 + ciphertext.size());  // one allocation: growing would free a copy of dk[16:32] unwiped
  append(buf, dk.sub(16, 16));
  append(buf, ciphertext);
  Bytes32 mac = keccak256(buf);
  secure_wipe(buf.data(), buf.size());
  return mac;
}

Status check_address(const json& ks, const PrivateKey& key) {
  if (!ks.contains("address")) return ok_status();
  if (!ks["address"].is_string()) return bad("address", "address must be a string");
  std::string text = ks["address"].get<std::string>();
  if (!text.starts_with("0x")) text = "0x" + text;
  auto a = Address::parse(text);
  if (!a) return bad("address", "malformed address");
  if (*a != key.address()) return bad("address", "address does not match the decrypted key");
  return ok_status();
}

std::string hex_no_prefix(ByteView b) { return to_hex(b).substr(2); }

std::string uuid_v4() {
  std::array<std::uint8_t, 16> b{};
  detail::random_bytes(b.data(), b.size());
  b[6] = static_cast<std::uint8_t>((b[6] & 0x0f) | 0x40);
  b[8] = static_cast<std::uint8_t>((b[8] & 0x3f) | 0x80);
  std::string h = hex_no_prefix(b);
  return h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" + h.substr(16, 4) + "-" + h.substr(20);
}

}  // namespace

Status check_scrypt_params(const ScryptParams& p) {
  if (p.n < 2 || (p.n & (p.n - 1)) != 0) return make_error("invalid_scrypt_params", "n must be a power of two ≥ 2");
  if (p.r == 0 || p.p == 0) return make_error("invalid_scrypt_params", "r and p must be positive");
  if (p.n > kMaxScryptMemory / 128 / p.r || std::uint64_t(p.p) * p.r > (1u << 20))
    return make_error("invalid_scrypt_params", "scrypt parameters need more than 1 GiB");
  if (p.n * p.r > kMaxScryptWork / p.p)  // n·r ≤ 2^23 here, so the product cannot overflow
    return make_error("invalid_scrypt_params",
                      "scrypt work n·r·p above " + std::to_string(kMaxScryptWork) + " (8× geth's standard cost)");
  return ok_status();
}

Result<PrivateKey> decrypt_keystore(const json& ks, std::string_view password) {
  if (!ks.is_object()) return bad("", "keystore must be a JSON object");
  if (!ks.contains("version") || ks["version"] != 3) return bad("version", "only version 3 keystores are supported");
  const json* crypto = crypto_section(ks);
  if (!crypto) return bad("crypto", "missing crypto section");
  if (!crypto->contains("cipher") || (*crypto)["cipher"] != "aes-128-ctr")
    return make_error("unsupported_keystore", "cipher must be aes-128-ctr", "crypto.cipher");
  if (!crypto->contains("cipherparams") || !(*crypto)["cipherparams"].is_object())
    return bad("crypto.cipherparams", "missing cipherparams");
  auto iv = hex_at((*crypto)["cipherparams"], "iv", "crypto.cipherparams", 16);
  auto ciphertext = hex_at(*crypto, "ciphertext", "crypto", 32);
  auto mac = hex_at(*crypto, "mac", "crypto", 32);
  if (!iv) return iv.error();
  if (!ciphertext) return ciphertext.error();
  if (!mac) return mac.error();

  auto dk = derive_key(*crypto, password);
  if (!dk) return dk.error();
  Bytes32 expected = mac_of(*dk, *ciphertext);
  if (CRYPTO_memcmp(expected.bytes.data(), mac->data(), 32) != 0)
    return make_error("wrong_password", "wrong password (keystore MAC mismatch)");
  WipedBytes secret(32);
  detail::aes128_ctr(dk->sub(0, 16), *iv, *ciphertext, secret.data());
  auto key = PrivateKey::from_bytes(secret.view());
  if (!key) return bad("crypto.ciphertext", "decrypted bytes are not a valid secp256k1 key");
  if (auto st = check_address(ks, *key); !st) return st.error();
  return key;
}

json encrypt_keystore(const PrivateKey& key, std::string_view password, const ScryptParams& params) {
  if (auto st = check_scrypt_params(params); !st) throw std::invalid_argument(st.error().detail);
  std::array<std::uint8_t, 32> salt{};
  std::array<std::uint8_t, 16> iv{};
  detail::random_bytes(salt.data(), salt.size());
  detail::random_bytes(iv.data(), iv.size());
  WipedBytes dk(32);
  if (!detail::scrypt(password, salt, params, dk)) throw std::runtime_error("OpenSSL scrypt failed");
  Bytes ciphertext(32);
  detail::aes128_ctr(dk.sub(0, 16), iv, key.secret_bytes(), ciphertext.data());
  return {{"address", hex_no_prefix(key.address().view())},
          {"id", uuid_v4()},
          {"version", 3U},
          {"crypto",
           {{"cipher", "aes-128-ctr"},
            {"cipherparams", {{"iv", hex_no_prefix(iv)}}},
            {"ciphertext", hex_no_prefix(ciphertext)},
            {"kdf", "scrypt"},
            {"kdfparams",
             {{"dklen", 32U}, {"n", params.n}, {"p", params.p}, {"r", params.r}, {"salt", hex_no_prefix(salt)}}},
            {"mac", hex_no_prefix(mac_of(dk, ciphertext).view())}}}};
}

}  // namespace han::eip712
