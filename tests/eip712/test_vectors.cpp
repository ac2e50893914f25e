// Every case of the shared reference vectors (generated with ethers, eth-sig-util and viem) reproduced exactly.
#include <gtest/gtest.h>

#include <fstream>

#include "han/eip712/hash.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/typed_data.h"

using namespace han;
using nlohmann::json;

namespace {

json load_vectors() {
  std::ifstream in(std::string(HAN_REFERENCE_DIR) + "/vectors/eip712_vectors.json");
  EXPECT_TRUE(in.good()) << "missing reference vectors under " << HAN_REFERENCE_DIR;
  return json::parse(in);
}

json document_of(const json& v) {
  return {{"types", v["types"]}, {"primaryType", v["primaryType"]}, {"domain", v["domain"]}, {"message", v["message"]}};
}

std::string keccak_hex(const std::string& s) { return keccak256(std::string_view(s)).hex(); }

Bytes32 b32(const json& hex) { return *Bytes32::from_hex(hex.get<std::string>()); }

}  // namespace

TEST(Eip712Vectors, AllCasesReproduced) {
  json vectors = load_vectors();
  ASSERT_GE(vectors["vectors"].size(), 3u);
  for (const auto& v : vectors["vectors"]) {
    SCOPED_TRACE(v["label"].get<std::string>());
    json doc = document_of(v);
    auto hashes = eip712::hash_typed_data(doc);
    ASSERT_TRUE(hashes.ok()) << hashes.error().code << " " << hashes.error().field << " " << hashes.error().detail;
    EXPECT_EQ(hashes->domain_separator.hex(), v["domainSeparator"]);
    EXPECT_EQ(hashes->struct_hash.hex(), v["structHash"]);
    EXPECT_EQ(hashes->digest.hex(), v["digest"]);

    auto encoded = eip712::encode_type(v["types"], v["primaryType"]);
    ASSERT_TRUE(encoded.ok());
    EXPECT_EQ(*encoded, v["encodeType"]);
    EXPECT_EQ(keccak_hex(*encoded), v["typeHash"]);
    EXPECT_EQ(*eip712::encode_type(v["types"], "EIP712Domain"), v["encodeTypeDomain"]);

    auto key = PrivateKey::from_bytes(*from_hex(v["privateKey"].get<std::string>()));
    ASSERT_TRUE(key.ok());
    EXPECT_EQ(key->address().checksummed(), v["signer"]);
    Signature sig = sign_digest(*key, hashes->digest);
    EXPECT_EQ(sig.hex(), v["signature"]);
    EXPECT_EQ(sig.bytes[64], v["v"].get<int>());
    EXPECT_EQ(recover_signer(b32(v["digest"]), sig)->checksummed(), v["signer"]);
  }
}

TEST(Eip712Vectors, NonCanonicalSignaturesRefused) {
  const json vectors = load_vectors();  // kept alive: a range-for over a temporary's member would dangle
  for (const auto& v : vectors["vectors"]) {
    SCOPED_TRACE(v["label"].get<std::string>());
    Bytes32 digest = b32(v["digest"]);
    for (const char* which : {"high_s_signature", "v01_signature"}) {
      auto sig = Signature::from_hex(v["negative"][which].get<std::string>());
      ASSERT_TRUE(sig.ok());
      EXPECT_EQ(recover_signer(digest, *sig).error().code, "invalid_signature") << which;
    }
  }
}

TEST(Eip712Vectors, RangeChecksAsEthers) {
  json v = load_vectors()["vectors"][0];
  auto with_value = [&](const char* type, json value) {
    json doc = {{"types", {{"T", {{{"name", "x"}, {"type", type}}}}}},
                {"primaryType", "T"},
                {"domain", v["domain"]},
                {"message", {{"x", value}}}};
    return eip712::hash_typed_data(doc);
  };
  EXPECT_EQ(with_value("uint8", 256).error().code, "out_of_range");
  EXPECT_EQ(with_value("uint8", 256).error().field, "message.x");
  EXPECT_EQ(with_value("int8", 128).error().code, "out_of_range");
  EXPECT_EQ(with_value("uint8", -1).error().code, "out_of_range");
  EXPECT_TRUE(with_value("uint8", 255).ok());
  EXPECT_TRUE(with_value("int8", -128).ok());
}
