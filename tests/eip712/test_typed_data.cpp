// Strictness of the generic EIP-712 encoder: every refusal names its code and the input path.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>

#include "han/eip712/hash.h"
#include "han/eip712/json_strict.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/typed_data.h"

using namespace han;
using nlohmann::json;

namespace {

json mail() {
  return json::parse(R"({
    "types": {
      "EIP712Domain": [{"name":"name","type":"string"},{"name":"version","type":"string"},
                       {"name":"chainId","type":"uint256"},{"name":"verifyingContract","type":"address"}],
      "Person": [{"name":"name","type":"string"},{"name":"wallet","type":"address"}],
      "Mail": [{"name":"from","type":"Person"},{"name":"to","type":"Person"},{"name":"contents","type":"string"}]
    },
    "primaryType": "Mail",
    "domain": {"name":"Ether Mail","version":"1","chainId":1,
               "verifyingContract":"0xCcCCccccCCCCcCCCCCCcCcCccCcCCCcCcccccccC"},
    "message": {"from":{"name":"Cow","wallet":"0xCD2a3d9F938E13CD947Ec05AbC7FE734Df8DD826"},
                "to":{"name":"Bob","wallet":"0xbBbBBBBbbBBBbbbBbbBbbbbBBbBbbbbBbBbbBBbB"},
                "contents":"Hello, Bob!"}
  })");
}

// A one-struct document with a single field `x` of `type`.
json single(const std::string& type, const json& value) {
  return {{"types", {{"T", {{{"name", "x"}, {"type", type}}}}}},
          {"primaryType", "T"},
          {"domain", {{"name", "D"}}},
          {"message", {{"x", value}}}};
}

void expect_error(const json& doc, const std::string& code, const std::string& field) {
  auto r = eip712::hash_typed_data(doc);
  ASSERT_FALSE(r.ok()) << "accepted: " << doc.dump();
  EXPECT_EQ(r.error().code, code) << r.error().detail;
  EXPECT_EQ(r.error().field, field) << r.error().detail;
}

const char* kMailDigest = "0xbe609aee343fb3c4b28e1df9e632fca64fcfaede20f02e86244efddf30957bd2";

}  // namespace

TEST(TypedData, MailDigestAndDomainDerivedWhenTypeAbsent) {
  json doc = mail();
  EXPECT_EQ(eip712::hash_typed_data(doc)->digest.hex(), kMailDigest);
  doc["types"].erase("EIP712Domain");  // ethers/viem derive the domain type from the domain's keys
  EXPECT_EQ(eip712::hash_typed_data(doc)->digest.hex(), kMailDigest);
}

TEST(TypedData, UnknownAndMissingFieldsNamePath) {
  json doc = mail();
  doc["message"]["from"]["age"] = 3;
  expect_error(doc, "unknown_field", "message.from.age");
  doc = mail();
  doc["message"]["to"].erase("wallet");
  expect_error(doc, "missing_field", "message.to.wallet");
  doc = mail();
  doc["domain"]["salt2"] = "0x00";
  expect_error(doc, "unknown_field", "domain.salt2");
  doc = mail();
  doc["domain"].erase("chainId");  // declared in EIP712Domain but absent
  expect_error(doc, "missing_field", "domain.chainId");
  doc = mail();
  doc["extra"] = 1;
  expect_error(doc, "unknown_field", "extra");
}

TEST(TypedData, UnusedAndUndefinedTypes) {
  json doc = mail();
  doc["types"]["Orphan"] = json::array({{{"name", "a"}, {"type", "uint8"}}});
  expect_error(doc, "unused_type", "types.Orphan");
  doc = mail();
  doc["types"]["Mail"][0]["type"] = "Persn";
  expect_error(doc, "unknown_type", "types.Mail.from");
  doc = mail();
  doc["primaryType"] = "Nope";
  expect_error(doc, "unknown_type", "primaryType");
}

TEST(TypedData, MalformedTypeDefinitions) {
  expect_error(single("uint", 1), "unknown_type", "types.T.x");  // bare uint changes the type hash: refused
  expect_error(single("uint7", 1), "unknown_type", "types.T.x");
  expect_error(single("uint264", 1), "unknown_type", "types.T.x");
  expect_error(single("bytes33", "0x"), "unknown_type", "types.T.x");
  expect_error(single("bytes0", "0x"), "unknown_type", "types.T.x");
  expect_error(single("uint8[", 1), "invalid_type", "types.T.x");
  expect_error(single("uint8[0]", json::array()), "invalid_type", "types.T.x");
  expect_error(single("uint8[01]", json::array({1})), "invalid_type", "types.T.x");
  json doc = single("uint8", 1);
  doc["types"]["T"].push_back({{"name", "x"}, {"type", "uint16"}});
  expect_error(doc, "invalid_type", "types.T.x");
  doc = mail();
  doc["types"]["EIP712Domain"][0]["type"] = "bytes32";  // non-standard domain type: libraries would disagree
  expect_error(doc, "invalid_type", "types.EIP712Domain[0]");
}

TEST(TypedData, IntegerRangesAndForms) {
  for (unsigned bits = 8; bits <= 256; bits += 8) {
    std::string max = (boost::multiprecision::cpp_int(1) << bits).str();
    std::string below = max;
    below.back() = static_cast<char>(below.back() - 1);  // 2^N ends in 2,4,6,8: no borrow
    EXPECT_TRUE(eip712::hash_typed_data(single("uint" + std::to_string(bits), below)).ok()) << bits;
    expect_error(single("uint" + std::to_string(bits), max), "out_of_range", "message.x");
  }
  EXPECT_TRUE(eip712::hash_typed_data(
                  single("int256", "-57896044618658097711785492504343953926634992332820282019728792003956564819968"))
                  .ok());
  expect_error(single("int256", "57896044618658097711785492504343953926634992332820282019728792003956564819968"),
               "out_of_range", "message.x");
  // The same value as number, decimal string, hex string and integral float gives the same hash.
  auto h = eip712::hash_typed_data(single("int64", -255))->digest;
  EXPECT_EQ(eip712::hash_typed_data(single("int64", "-255"))->digest, h);
  EXPECT_EQ(eip712::hash_typed_data(single("int64", "-0xff"))->digest, h);
  EXPECT_EQ(eip712::hash_typed_data(single("int64", -255.0))->digest, h);
  for (json bad : {json("1.5"), json(" 1"), json("+1"), json("0x"), json(""), json(1.5), json(true), json(nullptr),
                   json(9007199254740992ULL), json("1e3")})
    expect_error(single("uint64", bad), "invalid_value", "message.x");
}

TEST(TypedData, BytesAndAddresses) {
  EXPECT_TRUE(eip712::hash_typed_data(single("bytes4", "0x12345678")).ok());
  expect_error(single("bytes4", "0x123456"), "invalid_length", "message.x");
  expect_error(single("bytes4", "0x1234567"), "invalid_hex", "message.x");
  expect_error(single("bytes", "12"), "invalid_hex", "message.x");
  expect_error(single("bytes", 12), "invalid_value", "message.x");
  expect_error(single("address", "0xCD2a3d9F938E13CD947Ec05AbC7FE734Df8DD827"), "invalid_address_checksum",
               "message.x");
  expect_error(single("address", "0x01"), "invalid_address", "message.x");
  expect_error(single("bool", 1), "invalid_value", "message.x");
  expect_error(single("string", 1), "invalid_value", "message.x");
  // bytesN is right-padded, bytes is hashed: they differ for the same input.
  EXPECT_NE(eip712::hash_typed_data(single("bytes4", "0x12345678"))->digest,
            eip712::hash_typed_data(single("bytes", "0x12345678"))->digest);
}

// Review defect: from_hex took an upper-case 0X prefix. viem refuses it for bytesN and addresses, eth-sig-util
// for signatures, and ethers and viem hash a "0X…" bytes value differently (tests/node/crosscheck.mjs).
TEST(TypedData, UpperCaseHexPrefixIsRefused) {
  const std::string lower_address = "cd2a3d9f938e13cd947ec05abc7fe734df8dd826";
  ASSERT_TRUE(eip712::hash_typed_data(single("address", "0x" + lower_address)).ok());
  ASSERT_TRUE(eip712::hash_typed_data(single("bytes", "0x1234")).ok());
  expect_error(single("bytes4", "0X12345678"), "invalid_hex", "message.x");
  expect_error(single("bytes32", "0X" + std::string(64, 'a')), "invalid_hex", "message.x");
  expect_error(single("bytes", "0X1234"), "invalid_hex", "message.x");
  expect_error(single("address", "0X" + lower_address), "invalid_address", "message.x");
  const std::string sig = std::string(128, '1') + "1b";
  ASSERT_TRUE(Signature::from_hex("0x" + sig).ok());
  EXPECT_EQ(Signature::from_hex("0X" + sig).error().code, "invalid_signature");
  EXPECT_EQ(Bytes32::from_hex("0X" + std::string(64, 'a')).error().code, "invalid_hex");
  EXPECT_EQ(from_hex("0X").error().code, "invalid_hex");
}

TEST(TypedData, ArraysFixedDynamicAndNested) {
  EXPECT_TRUE(eip712::hash_typed_data(single("uint8[2][]", json::parse("[[1,2],[3,4]]"))).ok());
  expect_error(single("uint8[2][]", json::parse("[[1,2],[3]]")), "wrong_array_length", "message.x[1]");
  expect_error(single("uint8[3]", json::parse("[1,2]")), "wrong_array_length", "message.x");
  expect_error(single("uint8[][2]", json::parse("[[1],[2,300]]")), "out_of_range", "message.x[1][1]");
  expect_error(single("uint8[]", 5), "invalid_value", "message.x");
  // An array word is keccak256 of the element words: an empty dynamic array hashes the empty string.
  json types = {{"T", {{{"name", "x"}, {"type", "uint8[]"}}}}};
  auto empty = eip712::hash_struct(types, "T", {{"x", json::array()}});
  Bytes enc;
  append(enc, keccak256(std::string_view("T(uint8[] x)")).view());
  append(enc, keccak256(std::string_view("")).view());
  EXPECT_EQ(*empty, keccak256(enc));
}

TEST(TypedData, ErrorPathThroughNestedStructArrays) {
  json doc = json::parse(R"({
    "types": {"Root": [{"name":"items","type":"Item[]"}],
              "Item": [{"name":"physics","type":"Phys"}],
              "Phys": [{"name":"trackedMs","type":"uint32"}]},
    "primaryType": "Root", "domain": {},
    "message": {"items": [{"physics": {"trackedMs": 1}}, {"physics": {"trackedMs": 4294967296}}]}})");
  expect_error(doc, "out_of_range", "message.items[1].physics.trackedMs");
}

TEST(TypedData, EncodeTypeSortsDependenciesAndAllowsRecursion) {
  json types = json::parse(R"({
    "Z": [{"name":"b","type":"B[]"},{"name":"a","type":"A"}],
    "A": [{"name":"x","type":"uint8"}], "B": [{"name":"a","type":"A[2]"},{"name":"z","type":"Z[]"}]})");
  EXPECT_EQ(*eip712::encode_type(types, "Z"), "Z(B[] b,A a)A(uint8 x)B(A[2] a,Z[] z)");
  json doc = {{"types", types},
              {"primaryType", "Z"},
              {"domain", json::object()},
              {"message", json::parse(R"({"b": [], "a": {"x": 1}})")}};
  EXPECT_TRUE(eip712::hash_typed_data(doc).ok());
}

TEST(TypedData, RefusesPathologicalDepth) {
  json types = json::parse(R"({"N": [{"name":"next","type":"N[]"}]})");
  json value = {{"next", json::array()}};
  for (int i = 0; i < 100; ++i) value = {{"next", json::array({value})}};
  EXPECT_EQ(eip712::hash_struct(types, "N", value).error().code, "too_deep");
}

// ---- Hostile documents (issue 9, defect 1): bounded type strings and field counts, and work that grows
// linearly with the input; timings of such inputs in docs/fuzzing.md (bench_hostile_inputs).

namespace {

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

}  // namespace

TEST(TypedDataLimits, HalfAMillionArraySuffixesAreRefusedByLength) {
  // The probe that took 28 s: `uint256` followed by 500 000 `[]` (1 MB).
  expect_error(single("uint256" + repeat("[]", 500000), json::array()), "invalid_type", "types.T[0]");
  expect_error(single("uint256" + repeat("[]", 125), json::array()), "invalid_type", "types.T[0]");  // 257 chars
}

TEST(TypedDataLimits, DeepArraysWithinTheLengthStillHash) {
  // 64 levels of `[]` is the deepest value the encoder accepts; the type string stays under the length cap.
  json v = json::array();
  for (int i = 0; i < 60; ++i) v = json::array({v});
  EXPECT_TRUE(eip712::hash_typed_data(single("uint8" + repeat("[]", 61), v)).ok());
}

TEST(TypedDataLimits, FieldAndStructCountsAreCapped) {
  json fields = json::array();
  json message = json::object();
  for (int i = 0; i < 257; ++i) {
    fields.push_back({{"name", "f" + std::to_string(i)}, {"type", "uint8"}});
    message["f" + std::to_string(i)] = 1;
  }
  json doc = {{"types", {{"T", fields}}}, {"primaryType", "T"}, {"domain", {{"name", "D"}}}, {"message", message}};
  expect_error(doc, "too_many_fields", "types.T");
  fields.erase(fields.size() - 1);
  message.erase("f256");
  doc["types"]["T"] = fields;
  doc["message"] = message;
  EXPECT_TRUE(eip712::hash_typed_data(doc).ok());

  json types = json::object();
  for (int i = 0; i < 257; ++i) types["S" + std::to_string(i)] = json::array({{{"name", "x"}, {"type", "uint8"}}});
  expect_error({{"types", types}, {"primaryType", "S0"}, {"domain", {{"name", "D"}}}, {"message", {{"x", 1}}}},
               "too_many_types", "types");
}

TEST(TypedDataLimits, ManyUnknownMessageKeysAreFoundWithoutScanningFields) {
  // 50 000 keys against a 256-field struct: each key is a map lookup (this was 50 000 × fields compares).
  json fields = json::array();
  for (int i = 0; i < 256; ++i) fields.push_back({{"name", "f" + std::to_string(i)}, {"type", "uint8"}});
  json message = json::object();
  for (int i = 0; i < 50000; ++i) message["f" + std::to_string(i)] = 1;
  json doc = {{"types", {{"T", fields}}}, {"primaryType", "T"}, {"domain", {{"name", "D"}}}, {"message", message}};
  auto r = eip712::hash_typed_data(doc);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "unknown_field");
}

TEST(TypedDataLimits, DuplicateKeysInTheTextAreRefused) {
  const std::string text =
      R"({"types":{"T":[{"name":"x","type":"uint8"}]},"primaryType":"T","domain":{"name":"D"},)"
      R"("message":{"x":1,"x":2}})";
  auto doc = eip712::parse_json_strict(text);
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().code, "json_duplicate_key");
  EXPECT_EQ(doc.error().field, "message.x");
}
