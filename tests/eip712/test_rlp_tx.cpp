// RLP (the yellow paper's and the Ethereum wiki's examples) and EIP-1559 transactions (vectors computed with
// ethers 6.17.0 Transaction + SigningKey for the same fields and key).
#include <gtest/gtest.h>

#include "han/eip712/rlp.h"
#include "han/eip712/transaction.h"

using namespace han;
using rlp::Item;

namespace {

Item s(const std::string& text) { return Item::bytes(Bytes(text.begin(), text.end())); }
std::string enc(const Item& i) { return to_hex(rlp::encode(i)); }

PrivateKey test_key() {
  return PrivateKey::from_bytes(*from_hex("0x4c0883a69102937d6231471b5dbb6204fe5129617082792ae468d01a3f362318"))
      .value();
}

tx::Eip1559Transaction sample_tx() {
  tx::Eip1559Transaction t;
  t.chain_id = 84532;
  t.nonce = 7;
  t.max_priority_fee_per_gas = 1500000000;
  t.max_fee_per_gas = 30000000000ULL;
  t.gas_limit = 100000;
  t.to = *Address::parse("0x5FbDB2315678afecb367f032d93F642f64180aa3");
  t.value = uint256("12345678901234567890");
  t.data = *from_hex(
      "0xa9059cbb0000000000000000000000002c7536e3605d9c16a7a3d7b1898e529396a65c23"
      "0000000000000000000000000000000000000000000000000000000000000001");
  Bytes32 key1;
  key1.bytes[31] = 1;
  t.access_list = {{*Address::parse("0x70997970C51812dc3A010C7d01b50e0d17dc79C8"), {key1}}};
  return t;
}

const char* kSampleRaw =
    "0x02f8f583014a34078459682f008506fc23ac00830186a0945fbdb2315678afecb367f032d93f642f64180aa388ab54a98ceb1f0ad2b844"
    "a9059cbb0000000000000000000000002c7536e3605d9c16a7a3d7b1898e529396a65c2300000000000000000000000000000000000000"
    "00000000000000000000000001f838f79470997970c51812dc3a010c7d01b50e0d17dc79c8e1a000000000000000000000000000000000"
    "0000000000000000000000000000000180a08000b7c3f4820939e1d480863b8f4b70392bb82adc7acfd9de8fe60e329b53fca079e8fb83"
    "b4552f57d1fceca18c0545189a40cc9f8e3449a11287a43c902ea806";

}  // namespace

TEST(Rlp, SpecExamples) {
  EXPECT_EQ(enc(s("dog")), "0x83646f67");
  EXPECT_EQ(enc(Item::list({s("cat"), s("dog")})), "0xc88363617483646f67");
  EXPECT_EQ(enc(s("")), "0x80");
  EXPECT_EQ(enc(Item::list({})), "0xc0");
  EXPECT_EQ(enc(Item::uint(0)), "0x80");
  EXPECT_EQ(enc(Item::bytes({0})), "0x00");
  EXPECT_EQ(enc(Item::uint(15)), "0x0f");
  EXPECT_EQ(enc(Item::uint(1024)), "0x820400");
  Item e = Item::list({});
  EXPECT_EQ(enc(Item::list({e, Item::list({e}), Item::list({e, Item::list({e})})})), "0xc7c0c1c0c3c0c1c0");
  Item lorem = s("Lorem ipsum dolor sit amet, consectetur adipisicing elit");
  EXPECT_EQ(enc(lorem).substr(0, 8), "0xb8384c");
  EXPECT_EQ(rlp::encode(lorem).size(), 58u);
}

TEST(Rlp, DecodeRoundTripAndStrictness) {
  Item nested = Item::list({s("cat"), Item::list({Item::uint(1024), s(std::string(60, 'x'))}), s("")});
  auto back = rlp::decode(rlp::encode(nested));
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(*back == nested);
  // wrapped single byte, short length in long form, truncated, trailing byte, truncated list, leading-zero length
  for (const char* bad : {"0x817f", "0xb80100", "0x83646f", "0x83646f6700", "0xc3836461", "0xb900380000"}) {
    auto r = rlp::decode(*from_hex(bad));
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().code, "invalid_rlp") << bad;
  }
  EXPECT_FALSE(rlp::to_uint(Item::bytes({0, 1}), "x").ok());
  EXPECT_EQ(*rlp::to_uint(Item::uint(1024), "x"), 1024);
}

TEST(Transaction, SignMatchesEthers) {
  tx::Eip1559Transaction t = sample_tx();
  EXPECT_EQ(t.signing_hash().hex(), "0x7b9c8b0d0a7ba97e1311c76cb24c47dc317a63070c885880cf13cfe604bb2f67");
  tx::SignedTransaction signed_tx = tx::sign(t, test_key());
  EXPECT_EQ(to_hex(signed_tx.raw()), kSampleRaw);
  EXPECT_EQ(signed_tx.hash().hex(), "0x755f4d3f57daaec064d0f33231b1894b9e62f3fff77a64480a8934922b895fea");
  EXPECT_EQ(signed_tx.sender()->checksummed(), "0x2c7536E3605D9C16a7a3D7b1898e529396a65c23");
}

TEST(Transaction, ContractCreationWithZeroFields) {
  tx::Eip1559Transaction t;
  t.chain_id = 1;
  t.gas_limit = 53000;
  t.data = {0x60, 0x80};
  EXPECT_EQ(to_hex(tx::sign(t, test_key()).raw()),
            "0x02f8500180808082cf088080826080c001a0f90aa7700f3940890c021fe961fcc5bdb6fa1001b3a783c1e4d25b7b40ca214ba07"
            "3bf979c0501ad81eb10bfdcb77b68517af707f557988221fd1a065f6b19bda2");
}

TEST(Transaction, DecodeSignedRoundTrip) {
  auto decoded = tx::decode_signed(*from_hex(kSampleRaw));
  ASSERT_TRUE(decoded.ok()) << decoded.error().code << " " << decoded.error().field;
  EXPECT_TRUE(decoded->tx == sample_tx());
  EXPECT_EQ(to_hex(decoded->raw()), kSampleRaw);
  EXPECT_EQ(decoded->sender()->checksummed(), "0x2c7536E3605D9C16a7a3D7b1898e529396a65c23");
  Bytes legacy = *from_hex(kSampleRaw);
  legacy[0] = 0x01;
  EXPECT_EQ(tx::decode_signed(legacy).error().field, "type");
  Bytes cut = *from_hex(kSampleRaw);
  cut.pop_back();
  EXPECT_FALSE(tx::decode_signed(cut).ok());
}
