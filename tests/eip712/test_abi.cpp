// Solidity ABI: the Solidity documentation's examples, plus vectors computed with ethers 6.17.0 AbiCoder.
#include <gtest/gtest.h>

#include "han/eip712/abi.h"
#include "han/eip712/hash.h"

using namespace han;
using namespace han::abi;

namespace {

AbiValue u(long long v) { return AbiValue::integer(Int(v)); }
AbiValue str(const char* s) { return AbiValue::string(s); }
AbiValue raw(const char* s) { return AbiValue::bytes(Bytes(s, s + std::strlen(s))); }
AbiValue addr(const char* hex) { return AbiValue::address(*Address::parse(hex)); }
AbiValue list(std::vector<AbiValue> items) { return AbiValue::list(std::move(items)); }

std::vector<AbiType> types(std::initializer_list<const char*> texts) {
  std::vector<AbiType> out;
  for (const char* t : texts) out.push_back(*AbiType::parse(t));
  return out;
}

// Encodes, compares with the expected hex, and decodes back to the same values.
void round_trip(const std::vector<AbiType>& ts, const std::vector<AbiValue>& vs, const std::string& hex) {
  auto enc = encode(ts, vs);
  ASSERT_TRUE(enc.ok()) << enc.error().code << " " << enc.error().field;
  EXPECT_EQ(to_hex(*enc), hex);
  auto dec = decode(ts, *enc);
  ASSERT_TRUE(dec.ok()) << dec.error().code << " " << dec.error().field;
  EXPECT_TRUE(*dec == vs);
}

std::string sel_hex(const char* signature) { return to_hex(selector(signature)); }

}  // namespace

TEST(Abi, Selectors) {
  EXPECT_EQ(sel_hex("transfer(address,uint256)"), "0xa9059cbb");
  EXPECT_EQ(sel_hex("baz(uint32,bool)"), "0xcdcd77c0");
  EXPECT_EQ(to_hex(Function::parse_signature("sam(bytes,bool,uint256[])")->selector()), "0xa5643bf2");
  EXPECT_EQ(Function::parse_signature("f(uint,int[2],(bytes,uint8)[])")->signature(),
            "f(uint256,int256[2],(bytes,uint8)[])");
  EXPECT_FALSE(Function::parse_signature("f(uint7)").ok());
  EXPECT_FALSE(Function::parse_signature("f(uint256").ok());
  EXPECT_FALSE(Function::parse_signature("1f()").ok());
}

TEST(Abi, SolidityDocExamples) {
  round_trip(types({"uint32", "bool"}), {u(69), AbiValue::boolean(true)},
             "0x0000000000000000000000000000000000000000000000000000000000000045"
             "0000000000000000000000000000000000000000000000000000000000000001");
  round_trip(types({"bytes", "bool", "uint256[]"}), {raw("dave"), AbiValue::boolean(true), list({u(1), u(2), u(3)})},
             "0x0000000000000000000000000000000000000000000000000000000000000060"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "00000000000000000000000000000000000000000000000000000000000000a0"
             "0000000000000000000000000000000000000000000000000000000000000004"
             "6461766500000000000000000000000000000000000000000000000000000000"
             "0000000000000000000000000000000000000000000000000000000000000003"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000003");
  round_trip(types({"uint256", "uint32[]", "bytes10", "bytes"}),
             {u(0x123), list({u(0x456), u(0x789)}), raw("1234567890"), raw("Hello, world!")},
             "0x0000000000000000000000000000000000000000000000000000000000000123"
             "0000000000000000000000000000000000000000000000000000000000000080"
             "3132333435363738393000000000000000000000000000000000000000000000"
             "00000000000000000000000000000000000000000000000000000000000000e0"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000456"
             "0000000000000000000000000000000000000000000000000000000000000789"
             "000000000000000000000000000000000000000000000000000000000000000d"
             "48656c6c6f2c20776f726c642100000000000000000000000000000000000000");
  round_trip(types({"uint256[][]", "string[]"}),
             {list({list({u(1), u(2)}), list({u(3)})}), list({str("one"), str("two"), str("three")})},
             "0x0000000000000000000000000000000000000000000000000000000000000040"
             "0000000000000000000000000000000000000000000000000000000000000140"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000040"
             "00000000000000000000000000000000000000000000000000000000000000a0"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "0000000000000000000000000000000000000000000000000000000000000003"
             "0000000000000000000000000000000000000000000000000000000000000003"
             "0000000000000000000000000000000000000000000000000000000000000060"
             "00000000000000000000000000000000000000000000000000000000000000a0"
             "00000000000000000000000000000000000000000000000000000000000000e0"
             "0000000000000000000000000000000000000000000000000000000000000003"
             "6f6e650000000000000000000000000000000000000000000000000000000000"
             "0000000000000000000000000000000000000000000000000000000000000003"
             "74776f0000000000000000000000000000000000000000000000000000000000"
             "0000000000000000000000000000000000000000000000000000000000000005"
             "7468726565000000000000000000000000000000000000000000000000000000");
}

TEST(Abi, TuplesWithDynamicMembersAndNegativeInts) {
  Bytes b32(32, 0x11);
  round_trip(types({"(int8,(string,address)[2])", "bytes32"}),
             {list({u(-5), list({list({str("a"), addr("0x0000000000000000000000000000000000000001")}),
                                 list({str("bc"), addr("0x0000000000000000000000000000000000000002")})})}),
              AbiValue::bytes(b32)},
             "0x0000000000000000000000000000000000000000000000000000000000000040"
             "1111111111111111111111111111111111111111111111111111111111111111"
             "fffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffb"
             "0000000000000000000000000000000000000000000000000000000000000040"
             "0000000000000000000000000000000000000000000000000000000000000040"
             "00000000000000000000000000000000000000000000000000000000000000c0"
             "0000000000000000000000000000000000000000000000000000000000000040"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "0000000000000000000000000000000000000000000000000000000000000001"
             "6100000000000000000000000000000000000000000000000000000000000000"
             "0000000000000000000000000000000000000000000000000000000000000040"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "0000000000000000000000000000000000000000000000000000000000000002"
             "6263000000000000000000000000000000000000000000000000000000000000");
}

TEST(Abi, EncodeRefusesMismatches) {
  EXPECT_EQ(encode(types({"uint8"}), {u(256)}).error().code, "out_of_range");
  EXPECT_EQ(encode(types({"int8"}), {u(-129)}).error().code, "out_of_range");
  EXPECT_EQ(encode(types({"uint256"}), {u(-1)}).error().code, "out_of_range");
  EXPECT_EQ(encode(types({"bytes4"}), {raw("abc")}).error().code, "invalid_length");
  EXPECT_EQ(encode(types({"uint8[2]"}), {list({u(1)})}).error().code, "wrong_array_length");
  auto r = encode(types({"bool", "(uint8,string)"}), {AbiValue::boolean(true), list({u(1), u(2)})});
  EXPECT_EQ(r.error().code, "abi_value_mismatch");
  EXPECT_EQ(r.error().field, "args[1][1]");
}

TEST(Abi, DecodeIsStrict) {
  auto ok = *encode(types({"string"}), {str("hi")});
  Bytes truncated(ok.begin(), ok.end() - 1);
  EXPECT_EQ(decode(types({"string"}), truncated).error().code, "invalid_abi_data");
  Bytes dirty = ok;
  dirty.back() = 1;  // padding after "hi"
  EXPECT_EQ(decode(types({"string"}), dirty).error().code, "invalid_abi_data");
  Bytes bad_offset = ok;
  bad_offset[31] = 0xff;
  EXPECT_EQ(decode(types({"string"}), bad_offset).error().code, "invalid_abi_data");
  Bytes word(32, 0);
  word[31] = 2;
  EXPECT_EQ(decode(types({"bool"}), word).error().code, "invalid_abi_data");
  word[0] = 1;
  EXPECT_EQ(decode(types({"uint8"}), word).error().code, "invalid_abi_data");
  EXPECT_EQ(decode(types({"address"}), word).error().code, "invalid_abi_data");
  // A dynamic array claiming 2^40 elements must fail on length, not allocate.
  Bytes huge(64, 0);
  huge[31] = 0x20;
  huge[59] = 0x01;
  EXPECT_EQ(decode(types({"uint256[]"}), huge).error().code, "invalid_abi_data");
}

TEST(Abi, JsonAbiAndCallData) {
  auto fn = Function::from_json(nlohmann::json::parse(R"({"type":"function","name":"anchor",
    "inputs":[{"name":"cp","type":"tuple","components":[{"name":"treeSize","type":"uint64"},
              {"name":"rootHash","type":"bytes32"},{"name":"timestamp","type":"uint64"}]},
              {"name":"sigs","type":"bytes[]"}],
    "outputs":[{"name":"","type":"bool"}]})"));
  ASSERT_TRUE(fn.ok());
  EXPECT_EQ(fn->signature(), "anchor((uint64,bytes32,uint64),bytes[])");
  EXPECT_EQ(fn->inputs[0].names[1], "rootHash");
  std::vector<AbiValue> args = {list({u(3), AbiValue::bytes(Bytes(32, 7)), u(9)}), list({raw("sig")})};
  auto call = fn->encode_call(args);
  ASSERT_TRUE(call.ok());
  EXPECT_EQ(to_hex(ByteView(*call).first(4)), to_hex(selector("anchor((uint64,bytes32,uint64),bytes[])")));
  EXPECT_TRUE(*fn->decode_call(*call) == args);
  Bytes other = *call;
  other[0] ^= 1;
  EXPECT_FALSE(fn->decode_call(other).ok());
  Bytes yes(32, 0);
  yes[31] = 1;
  EXPECT_TRUE(*fn->decode_output(yes) == std::vector<AbiValue>{AbiValue::boolean(true)});
}

// Review defect: a field of the wrong JSON type threw nlohmann's type_error out of from_json (value() on
// {"indexed": 1}, inputs iterated whatever they were) instead of returning invalid_abi_type.
TEST(Abi, FromJsonRefusesWrongFieldTypes) {
  for (const char* text : {
           R"({"type":"event","name":"E","inputs":[{"type":"uint256","indexed":1}]})",
           R"({"type":"event","name":"E","inputs":[{"type":"uint256","name":7}]})",
           R"({"type":"event","name":"E","anonymous":"no","inputs":[]})",
           R"({"type":"event","name":"E","inputs":{"a":{"type":"uint256"}}})",
           R"({"type":7,"name":"E","inputs":[]})",
       }) {
    Result<Event> r = make_error("not_run", "");
    EXPECT_NO_THROW(r = Event::from_json(nlohmann::json::parse(text))) << text;
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().code, "invalid_abi_type") << text;
  }
  for (const char* text : {
           R"({"type":7,"name":"f","inputs":[]})",
           R"({"name":"f","inputs":[{"type":"tuple","components":[{"type":"uint8","name":1}]}]})",
       }) {
    Result<Function> r = make_error("not_run", "");
    EXPECT_NO_THROW(r = Function::from_json(nlohmann::json::parse(text))) << text;
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().code, "invalid_abi_type") << text;
  }
  EXPECT_TRUE(Event::from_json(nlohmann::json::parse(
                                   R"({"type":"event","name":"E","inputs":[{"type":"uint256","indexed":true}]})"))
                  .ok());
}

TEST(Abi, EventTopicsAndLogDecoding) {
  // Log produced by ethers' Interface.encodeEventLog for the same event.
  auto ev = Event::from_json(nlohmann::json::parse(R"({"type":"event","name":"Anchored","anonymous":false,
    "inputs":[{"name":"treeSize","type":"uint64","indexed":true},{"name":"rootHash","type":"bytes32","indexed":false},
              {"name":"note","type":"string","indexed":false},{"name":"by","type":"address","indexed":true},
              {"name":"tag","type":"string","indexed":true}]})"));
  ASSERT_TRUE(ev.ok());
  EXPECT_EQ(ev->signature(), "Anchored(uint64,bytes32,string,address,string)");
  EXPECT_EQ(ev->topic0().hex(), "0xcd22139740c562e40d20cbc2ec0a18e4b7b724f3b7dabc3a22d9b89589db58db");
  std::vector<Bytes32> topics = {
      ev->topic0(), *Bytes32::from_hex("0x000000000000000000000000000000000000000000000000000000000000002a"),
      *Bytes32::from_hex("0x0000000000000000000000002c7536e3605d9c16a7a3d7b1898e529396a65c23"),
      *Bytes32::from_hex("0x8a054a34556acecf59ed48541d3d25286b6b65dbfc3e9b5d65f0cd162b3760e4")};
  Bytes data = *from_hex(
      "0xabababababababababababababababababababababababababababababababab"
      "0000000000000000000000000000000000000000000000000000000000000040"
      "0000000000000000000000000000000000000000000000000000000000000006"
      "68c3a96c6c6f0000000000000000000000000000000000000000000000000000");
  auto values = ev->decode(topics, data);
  ASSERT_TRUE(values.ok()) << values.error().code << " " << values.error().detail;
  ASSERT_EQ(values->size(), 5u);
  EXPECT_EQ((*values)[0], u(42));
  EXPECT_EQ((*values)[1], AbiValue::bytes(Bytes(32, 0xab)));
  EXPECT_EQ((*values)[2], str("h\xc3\xa9llo"));
  EXPECT_EQ((*values)[3], addr("0x2c7536E3605D9C16a7a3D7b1898e529396a65c23"));
  Bytes32 tag_hash = keccak256(std::string_view("tagged"));
  EXPECT_EQ((*values)[4], AbiValue::bytes(Bytes(tag_hash.bytes.begin(), tag_hash.bytes.end())));
  topics.pop_back();
  EXPECT_EQ(ev->decode(topics, data).error().code, "abi_event_mismatch");
  topics.push_back(tag_hash);
  topics[0] = tag_hash;
  EXPECT_EQ(ev->decode(topics, data).error().code, "abi_event_mismatch");
}

// Found by fuzz_abi (tests/fuzz/corpus/abi/finding_empty_tuple_array): `()[]` decoded any element count from
// no data, so its re-encoding did not decode. Empty tuples are parameter lists, not types.
TEST(Abi, EmptyTupleIsOnlyAParameterList) {
  EXPECT_TRUE(AbiType::parse("()").ok());
  for (const char* text : {"()[]", "()[3]", "(())", "(uint8,())", "(())[]"})
    EXPECT_EQ(AbiType::parse(text).error().code, "invalid_abi_type") << text;
}

TEST(Abi, FixedArraySizesCannotOverflow) {
  EXPECT_TRUE(AbiType::parse("uint256[1024][512]").ok());                        // 16 MiB
  EXPECT_EQ(AbiType::parse("uint256[1024][513]").error().code, "invalid_abi_type");
  EXPECT_EQ(AbiType::parse("uint8[1048576][1048576][1048576]").error().code, "invalid_abi_type");  // 2^65 bytes
  EXPECT_TRUE(AbiType::parse("bytes[1048576]").ok());  // dynamic elements: 32-byte heads, bounded by the data
}

// Offsets may point several values at the same tail; without a bound a few kilobytes decode to billions
// of values. Decoding reads at most as many words as the data has.
TEST(Abi, OffsetReuseCannotMultiplyTheData) {
  // uint256[][] with 64 outer elements all pointing at one inner array of 64 words: 64·64 values from
  // about 130 words.
  Bytes data;
  auto word = [&](std::uint64_t v) {
    Bytes w(32, 0);
    for (int i = 0; i < 8; ++i) w[31 - i] = static_cast<std::uint8_t>(v >> (8 * i));
    data.insert(data.end(), w.begin(), w.end());
  };
  const std::uint64_t n = 64;
  word(32);  // offset of the outer array
  word(n);   // its length
  for (std::uint64_t i = 0; i < n; ++i) word(n * 32);  // every element's offset: the same inner array
  word(n);
  for (std::uint64_t i = 0; i < n; ++i) word(i);
  auto r = decode(types({"uint256[][]"}), data);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "invalid_abi_data");
  // The canonical encoding of the same values still decodes.
  std::vector<AbiValue> inner;
  for (std::uint64_t i = 0; i < n; ++i) inner.push_back(AbiValue::integer(i));
  std::vector<AbiValue> outer(n, AbiValue::list(inner));
  auto canonical = encode(types({"uint256[][]"}), {AbiValue::list(outer)});
  ASSERT_TRUE(canonical.ok());
  auto back = decode(types({"uint256[][]"}), *canonical);
  ASSERT_TRUE(back.ok()) << back.error().detail;
  EXPECT_EQ((*back)[0], AbiValue::list(outer));
}
