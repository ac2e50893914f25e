// V3 keystores: the shared reference file decrypts, round trips, and every malformed or wrong input is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "han/eip712/keystore.h"

using namespace han;
using namespace han::eip712;
using nlohmann::json;

namespace {

json reference_keystore() {
  std::ifstream in(std::string(HAN_REFERENCE_DIR) + "/vectors/keystore_v3_scrypt.json");
  EXPECT_TRUE(in.good());
  return json::parse(in);
}

json reference_expectations() {
  std::ifstream in(std::string(HAN_REFERENCE_DIR) + "/vectors/eip712_vectors.json");
  return json::parse(in)["keystore"];
}

constexpr ScryptParams kFast{1024, 8, 1};  // small N: tests only

}  // namespace

TEST(Keystore, DecryptsReferenceFile) {
  json ks = reference_keystore();
  json expect = reference_expectations();
  ASSERT_TRUE(ks.contains("Crypto"));  // the old geth capitalisation
  auto key = decrypt_keystore(ks, ks["_test_password"].get<std::string>());
  ASSERT_TRUE(key.ok()) << key.error().code << " " << key.error().field;
  EXPECT_EQ(key->address().checksummed(), expect["expectedAddress"]);
  EXPECT_EQ(to_hex(key->secret_bytes()), expect["expectedPrivateKey"]);
}

TEST(Keystore, WrongPasswordIsClearAndSecretFree) {
  json ks = reference_keystore();
  auto r = decrypt_keystore(ks, "correct horse battery stapl");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "wrong_password");
  EXPECT_EQ(r.error().detail.find("stapl"), std::string::npos);
}

TEST(Keystore, RoundTripWritesLowerCaseCrypto) {
  PrivateKey key = PrivateKey::generate();
  json ks = encrypt_keystore(key, "pässwörd", kFast);
  EXPECT_TRUE(ks.contains("crypto"));
  EXPECT_FALSE(ks.contains("Crypto"));
  EXPECT_EQ(ks["version"], 3);
  EXPECT_EQ(ks["address"], to_hex(key.address().view()).substr(2));
  EXPECT_EQ(ks["crypto"]["kdfparams"]["n"], 1024);
  EXPECT_EQ(ks["id"].get<std::string>()[14], '4');  // UUID v4
  auto back = decrypt_keystore(ks, "pässwörd");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->address(), key.address());
  EXPECT_EQ(decrypt_keystore(ks, "password").error().code, "wrong_password");
  // Fresh salt and iv every time.
  EXPECT_NE(encrypt_keystore(key, "x", kFast)["crypto"]["ciphertext"],
            encrypt_keystore(key, "x", kFast)["crypto"]["ciphertext"]);
}

TEST(Keystore, TamperingAndMalformedFields) {
  json good = reference_keystore();
  const std::string pw = good["_test_password"];
  json ks = good;
  ks["Crypto"]["ciphertext"] = "190af52fcb77c06f8c12e9b3b10c25e013beb35d6256f93a18bd786545cb20cb";
  EXPECT_EQ(decrypt_keystore(ks, pw).error().code, "wrong_password");
  ks = good;
  ks["Crypto"]["cipherparams"]["iv"] = "2222";
  EXPECT_EQ(decrypt_keystore(ks, pw).error().field, "crypto.cipherparams.iv");
  ks = good;
  ks["Crypto"]["kdfparams"].erase("salt");
  EXPECT_EQ(decrypt_keystore(ks, pw).error().field, "crypto.kdfparams.salt");
  ks = good;
  ks["Crypto"]["kdfparams"]["n"] = 1000;  // not a power of two
  EXPECT_EQ(decrypt_keystore(ks, pw).error().code, "invalid_keystore");
  ks = good;
  ks["Crypto"]["kdfparams"]["n"] = 1ULL << 40;  // would need terabytes
  EXPECT_EQ(decrypt_keystore(ks, pw).error().code, "invalid_keystore");
  ks = good;
  ks["Crypto"]["cipher"] = "aes-128-cbc";
  EXPECT_EQ(decrypt_keystore(ks, pw).error().code, "unsupported_keystore");
  ks = good;
  ks["version"] = 1;
  EXPECT_EQ(decrypt_keystore(ks, pw).error().field, "version");
  ks = good;
  ks["address"] = "0000000000000000000000000000000000000001";
  EXPECT_EQ(decrypt_keystore(ks, pw).error().field, "address");
  ks = good;
  ks.erase("Crypto");
  EXPECT_EQ(decrypt_keystore(ks, pw).error().field, "crypto");
  ks = good;
  ks["Crypto"]["mac"] = "0x" + ks["Crypto"]["mac"].get<std::string>();  // 0x-prefixed hex is accepted
  EXPECT_TRUE(decrypt_keystore(ks, pw).ok());
}

TEST(Keystore, Pbkdf2SecretStorageVector) {
  // The Web3 Secret Storage definition's PBKDF2-SHA-256 test vector (password "testpassword").
  json ks = json::parse(R"({"crypto":{"cipher":"aes-128-ctr","cipherparams":{"iv":"6087dab2f9fdbbfaddc31a909735c1e6"},
    "ciphertext":"5318b4d5bcd28de64ee5559e671353e16f075ecae9f99c7a79a38af5f869aa46","kdf":"pbkdf2",
    "kdfparams":{"c":262144,"dklen":32,"prf":"hmac-sha256",
                 "salt":"ae3cd4e7013836a3df6bd7241b12db061dbe2c6785853cce422d148a624ce0bd"},
    "mac":"517ead924a9d0dc3124507e3393d175ce3ff7c1e96529c6c555ce9e51205e9b2"},
    "id":"3198bc9c-6672-5ab3-d995-4942343ae5b6","version":3})");
  auto key = decrypt_keystore(ks, "testpassword");
  ASSERT_TRUE(key.ok()) << key.error().code;
  EXPECT_EQ(to_hex(key->secret_bytes()), "0x7a28b5ba57c53603b0b07b56bba752f7784bf506fa95edc395f5cf6c7514fe9d");
}

TEST(Keystore, ScryptParamsChecked) {
  EXPECT_TRUE(check_scrypt_params({}).ok());
  EXPECT_FALSE(check_scrypt_params({3, 8, 1}).ok());
  EXPECT_FALSE(check_scrypt_params({1024, 0, 1}).ok());
  EXPECT_THROW(encrypt_keystore(PrivateKey::generate(), "x", {1000, 8, 1}), std::invalid_argument);
}

TEST(Keystore, ScryptAndPbkdf2TotalWorkIsCappedBeforeAnyWork) {
  // n = 2^17, r = 8, p = 2^17 fits the memory cap but runs for hours: refused at once by n·r·p.
  EXPECT_FALSE(check_scrypt_params({1u << 17, 8, 1u << 17}).ok());
  EXPECT_EQ(check_scrypt_params({1u << 17, 8, 1u << 17}).error().code, "invalid_scrypt_params");
  EXPECT_TRUE(check_scrypt_params({1u << 18, 8, 8}).ok());    // 2^24: the cap itself
  EXPECT_FALSE(check_scrypt_params({1u << 18, 8, 9}).ok());   // just above
  EXPECT_TRUE(check_scrypt_params({4096, 8, 6}).ok());        // geth's light cost
  json ks = json::parse(R"({"crypto":{"cipher":"aes-128-ctr","cipherparams":{"iv":"6087dab2f9fdbbfaddc31a909735c1e6"},
    "ciphertext":"5318b4d5bcd28de64ee5559e671353e16f075ecae9f99c7a79a38af5f869aa46","kdf":"scrypt",
    "kdfparams":{"n":131072,"r":8,"p":131072,"dklen":32,
                 "salt":"ae3cd4e7013836a3df6bd7241b12db061dbe2c6785853cce422d148a624ce0bd"},
    "mac":"517ead924a9d0dc3124507e3393d175ce3ff7c1e96529c6c555ce9e51205e9b2"},"version":3})");
  auto r = decrypt_keystore(ks, "testpassword");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "invalid_keystore");
  EXPECT_EQ(r.error().field, "crypto.kdfparams");
  ks["crypto"]["kdf"] = "pbkdf2";
  ks["crypto"]["kdfparams"] = {{"c", 4294967295ULL}, {"dklen", 32}, {"prf", "hmac-sha256"},
                               {"salt", "ae3cd4e7013836a3df6bd7241b12db061dbe2c6785853cce422d148a624ce0bd"}};
  r = decrypt_keystore(ks, "testpassword");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "crypto.kdfparams.c");
  ks["crypto"]["kdfparams"]["c"] = (1u << 21) + 1;
  EXPECT_EQ(decrypt_keystore(ks, "testpassword").error().field, "crypto.kdfparams.c");
}
