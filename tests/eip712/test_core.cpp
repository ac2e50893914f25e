#include <gtest/gtest.h>

#include "han/eip712/bytes.h"
#include "han/eip712/hash.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/result.h"
#include "han/eip712/uint256.h"

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace han;

namespace {
Result<std::vector<std::string>> three_words() { return std::vector<std::string>{"alpha", "beta", "gamma"}; }
}  // namespace

// A temporary Result hands its value out by value: a reference into it would dangle once the full
// expression ends (`for (x : f().value())` was a stack-use-after-scope under ASan).
TEST(Result, ATemporaryGivesItsValueByValue) {
  using R = Result<std::vector<std::string>>;
  static_assert(std::is_same_v<decltype(std::declval<R>().value()), std::vector<std::string>>);
  static_assert(std::is_same_v<decltype(*std::declval<R>()), std::vector<std::string>>);
  static_assert(std::is_same_v<decltype(std::declval<R>().error()), Error>);
  static_assert(std::is_same_v<decltype(std::declval<R&>().value()), std::vector<std::string>&>);
  static_assert(std::is_same_v<decltype(std::declval<const R&>().value()), const std::vector<std::string>&>);
  std::string joined;
  for (const auto& w : three_words().value()) joined += w;  // under ASan this read freed stack before
  const auto& kept = *three_words();                           // lifetime-extended prvalue, not a dangling ref
  EXPECT_EQ(joined, "alphabetagamma");
  EXPECT_EQ(kept.at(2), "gamma");
  R failed = make_error("bad", "detail", "field");
  EXPECT_THROW((void)std::move(failed).value(), BadResultAccess);
  EXPECT_EQ(R(make_error("bad", "detail", "field")).error().field, "field");
}

TEST(Hex, RoundTripAndStrictness) {
  EXPECT_EQ(to_hex(*from_hex("0x00ffA0")), "0x00ffa0");
  EXPECT_FALSE(from_hex("00ff").ok());
  EXPECT_FALSE(from_hex("0x0ff").ok());
  EXPECT_FALSE(from_hex("0xzz").ok());
  EXPECT_EQ(from_hex_exact("0x0011", 3).error().code, "invalid_length");
}

TEST(Keccak, KnownValues) {
  EXPECT_EQ(keccak256(std::string_view("")).hex(),
            "0xc5d2460186f7233c927e7db2dcc703c0e500b653ca82273b7bfad8045d85a470");
  EXPECT_EQ(keccak256(std::string_view("abc")).hex(),
            "0x4e03657aea45a94fc7d47ba826c8d667c0d1e6e33a64a036ec44f58fa12d6c45");
}

TEST(Sha256, KnownValue) {
  EXPECT_EQ(sha256(ByteView()).hex(), "0xe3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Address, Eip55Vectors) {
  for (const char* a : {"0x5aAeb6053F3E94C9b9A09f33669435E7Ef1BeAed", "0xfB6916095ca1df60bB79Ce92cE3Ea74c37c5d359",
                        "0xdbF03B407c01E7cD3CBea99509d93f8DDDC8C6FB", "0xD1220A0cf47c7B9Be7A2E6BA89F429762e7b9aDb"}) {
    auto parsed = Address::parse(a);
    ASSERT_TRUE(parsed.ok()) << a;
    EXPECT_EQ(parsed->checksummed(), a);
  }
  EXPECT_EQ(Address::parse("0x5aAeb6053F3E94C9b9A09f33669435E7Ef1BeAeD").error().code, "invalid_address_checksum");
  EXPECT_TRUE(Address::parse("0x5aaeb6053f3e94c9b9a09f33669435e7ef1beaed").ok());
  EXPECT_FALSE(Address::parse("0x5aaeb6053f3e94c9b9a09f33669435e7ef1bea").ok());
}

TEST(Secp256k1, KnownKeyAddressAndSignRecover) {
  // Private key 1 → generator point address (well known).
  Bytes one(32, 0);
  one[31] = 1;
  auto key = PrivateKey::from_bytes(one);
  ASSERT_TRUE(key.ok());
  EXPECT_EQ(key->address().checksummed(), "0x7E5F4552091A69125d5DfCb7b8C2659029395Bdf");
  Bytes32 digest = keccak256(std::string_view("hello"));
  Signature sig = sign_digest(*key, digest);
  EXPECT_EQ(sign_digest(*key, digest), sig);  // RFC 6979: deterministic
  auto signer = recover_signer(digest, sig);
  ASSERT_TRUE(signer.ok());
  EXPECT_EQ(*signer, key->address());
}

TEST(Secp256k1, RefusesHighSAndBadV) {
  auto key = PrivateKey::generate();
  Bytes32 digest = keccak256(std::string_view("x"));
  Signature sig = sign_digest(key, digest);
  Signature bad_v = sig;
  bad_v.bytes[64] = 1;
  EXPECT_EQ(recover_signer(digest, bad_v).error().code, "invalid_signature");
  // s' = n - s, v flipped: the same signature in high-s form must be refused.
  uint256 n("0xFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFEBAAEDCE6AF48A03BBFD25E8CD0364141");
  uint256 s = from_be(ByteView(sig.bytes.data() + 32, 32));
  Bytes32 high = to_be32(n - s);
  Signature high_s = sig;
  std::copy(high.bytes.begin(), high.bytes.end(), high_s.bytes.begin() + 32);
  high_s.bytes[64] = sig.bytes[64] == 27 ? 28 : 27;
  EXPECT_EQ(recover_signer(digest, high_s).error().code, "invalid_signature");
  EXPECT_FALSE(PrivateKey::from_bytes(Bytes(32, 0)).ok());
}

TEST(PrivateKey, PrintsRedacted) {
  std::ostringstream os;
  os << PrivateKey::generate();
  EXPECT_EQ(os.str(), "<redacted>");
}

TEST(Uint256, DecimalAndBigEndian) {
  auto max = parse_uint256_decimal("115792089237316195423570985008687907853269984665640564039457584007913129639935");
  ASSERT_TRUE(max.ok());
  EXPECT_EQ(to_be32(*max).hex(), "0x" + std::string(64, 'f'));
  EXPECT_EQ(parse_uint256_decimal("115792089237316195423570985008687907853269984665640564039457584007913129639936")
                .error()
                .code,
            "uint256_overflow");
  EXPECT_FALSE(parse_uint256_decimal("01").ok());
  EXPECT_FALSE(parse_uint256_decimal("-1").ok());
  EXPECT_EQ(to_decimal(from_be(to_be32(uint256(123456789)).view())), "123456789");
}
