// Motion Credits (SPEC §6.2) with exact integer totals at uint256 scale: purchases at the configured
// price, routing by basis points (shares floor, the remainder to the largest pool), burn vs sink
// accounting, capacity per epoch, replay no-op, and the invariants re-derived by the integrity checker.
#include <gtest/gtest.h>

#include "han/registry/integrity.h"
#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

struct CreditsTest : ::testing::Test {
  TempDir dir;
  Address buyer = key_from_seed("buyer").address();
  Address sink = Address::parse("0x000000000000000000000000000000000000dEaD").value();

  std::unique_ptr<Registry> open(const LedgerConfig& ledger) {
    RegistryConfig c = test_config();
    c.ledger = ledger;
    return Registry::open(db_in(dir, "r.db"), c, {5000, false}).value();
  }
};

}  // namespace

TEST_F(CreditsTest, RoutesExactlyAtUint256Scale) {
  auto reg = open(test_config().ledger);
  const uint256 amount("1000000000000000000000000000000");  // 10^30 wei = 10^12 credits at 1 HAN
  const auto r = reg->purchase_credits({"0xt:1", buyer, amount, kTge + 10}).value();
  EXPECT_EQ(r.credits, 1'000'000'000'000u);
  EXPECT_EQ(r.epoch, 0u);
  const std::array<uint256, kPoolCount> want = {
      uint256("200000000000000000000000000000"), uint256("100000000000000000000000000000"),
      uint256("300000000000000000000000000000"), uint256("150000000000000000000000000000"),
      uint256("100000000000000000000000000000"), uint256("100000000000000000000000000000"),
      uint256("50000000000000000000000000000")};
  EXPECT_EQ(r.routed, want);
  EXPECT_EQ(reg->pool_totals().value(), want);
  const auto t = reg->contributor_totals(buyer).value();
  EXPECT_EQ(t.han_spent, amount);
  EXPECT_EQ(t.han_burned, want[0]);  // direct_burn: the burn pool is burned
  EXPECT_EQ(t.han_sunk, want[1]);    // the sink pool is always sunk
  EXPECT_EQ(reg->capacity(buyer, kTge + 10).value().credits, 1'000'000'000'000u);
  EXPECT_EQ(reg->capacity(buyer, kTge + 604800).value().credits, 0u);  // credits are for their epoch only
}

TEST_F(CreditsTest, RemainderGoesToLargestPoolAndSinkMode) {
  LedgerConfig l = test_config().ledger;
  l.credit_price_wei = uint256("1000000000000000001");
  l.routing_bps = {3333, 0, 3333, 0, 0, 3334, 0};
  l.burn_mode = BurnMode::sink_transfer;
  l.sink_address = sink;
  auto reg = open(l);
  const uint256 amount("1000000000007000001000000000007");  // (10^12 + 7) credits at 10^18 + 1 wei
  const auto r = reg->purchase_credits({"e1", buyer, amount, kTge + 604800 * 3}).value();
  EXPECT_EQ(r.credits, 1'000'000'000'007u);
  EXPECT_EQ(r.epoch, 3u);
  EXPECT_EQ(r.routed[0], uint256("333300000002333100333300000002"));
  EXPECT_EQ(r.routed[2], uint256("333300000002333100333300000002"));
  EXPECT_EQ(r.routed[5], uint256("333400000002333800333400000003"));  // floor + remainder 1
  EXPECT_EQ(r.routed[0] + r.routed[2] + r.routed[5], amount);
  const auto t = reg->contributor_totals(buyer).value();
  EXPECT_EQ(t.han_burned, 0);
  EXPECT_EQ(t.han_sunk, r.routed[0]);  // sink_transfer: the burn pool goes to the sink address
  reg.reset();
  EXPECT_TRUE(check_integrity(db_in(dir, "r.db")).value().ok());
}

TEST_F(CreditsTest, RefusesBadPurchasesAndReplaysAreNoOps) {
  auto reg = open(test_config().ledger);
  EXPECT_EQ(reg->purchase_credits({"a", buyer, 0, kTge}).error().code, "zero_amount");
  EXPECT_EQ(reg->purchase_credits({"b", buyer, uint256("1500000000000000000"), kTge}).error().code, "not_whole_credits");
  EXPECT_EQ(reg->purchase_credits({"c", buyer, uint256("12345678901234567890123456789000000000000000000"), kTge})
                .error().code,
            "credits_overflow");
  EXPECT_EQ(reg->purchase_credits({"", buyer, uint256("1000000000000000000"), kTge}).error().code, "missing_event_id");
  const CreditPurchase p{"d", buyer, uint256("2000000000000000000"), kTge};
  EXPECT_FALSE(reg->purchase_credits(p).value().replay);
  const auto again = reg->purchase_credits(p).value();
  EXPECT_TRUE(again.replay);
  EXPECT_EQ(again.credits, 2u);
  EXPECT_EQ(reg->contributor_totals(buyer).value().credits_bought, 2u);
  auto changed = p;
  changed.han_amount = uint256("3000000000000000000");
  EXPECT_EQ(reg->purchase_credits(changed).error().code, "event_id_conflict");
  // Nothing from the refused purchases was recorded.
  uint256 total = 0;
  // A named copy: ranging over `pool_totals().value()` would read the temporary Result after it is gone
  // (ASan stack-use-after-scope; the range-for keeps only the reference value() returns alive).
  const auto totals = reg->pool_totals().value();
  for (const auto& v : totals) total += v;
  EXPECT_EQ(total, uint256("2000000000000000000"));
}

TEST_F(CreditsTest, CapacityBaseThenCreditsThenOverCapacity) {
  auto reg = open(test_config().ledger);  // base capacity 3
  const auto oracle = key_from_seed("oracle");
  const auto& domain = reg->config().domain;
  const std::uint64_t t = kTge + 100;
  ASSERT_TRUE(reg->purchase_credits({"p", buyer, uint256("1000000000000000000"), t}).ok());  // +1
  for (std::uint64_t i = 0; i < 4; ++i) {
    EXPECT_FALSE(reserve_and_accept(*reg, make_request(i, oracle, domain, buyer, t)).value().over_capacity) << i;
  }
  const auto over = reserve_and_accept(*reg, make_request(4, oracle, domain, buyer, t)).value();
  EXPECT_TRUE(over.over_capacity);  // still attested and logged, weight 0
  EXPECT_EQ(over.weight, 0.0);
  EXPECT_EQ(over.stored.log_index, 4u);
  EXPECT_EQ(reg->capacity(buyer, t).value().used, 4u);
  // The next epoch starts from base capacity again.
  EXPECT_FALSE(reserve_and_accept(*reg, make_request(5, oracle, domain, buyer, t + 604800)).value().over_capacity);
  const auto records = reg->eligibility(buyer).value();
  ASSERT_EQ(records.size(), 6u);
  EXPECT_TRUE(records[4].over_capacity);
  EXPECT_EQ(records[4].credits_bought, 1u);
  EXPECT_EQ(records[4].han_burned_or_sunk, uint256("300000000000000000"));  // burn 20% + sink 10%
  reg.reset();
  EXPECT_TRUE(check_integrity(db_in(dir, "r.db")).value().ok());
}

TEST_F(CreditsTest, ConfigValidation) {
  LedgerConfig l = test_config().ledger;
  l.routing_bps = {5000, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(validate(l).error().field, "routing_bps");
  l = test_config().ledger;
  l.credit_price_wei = 0;
  EXPECT_EQ(validate(l).error().field, "credit_price_wei");
  l = test_config().ledger;
  l.burn_mode = BurnMode::sink_transfer;
  EXPECT_EQ(validate(l).error().field, "sink_address");
}
