// veHAN against hand-computed Curve-style values (SPEC §6.1): week rounding, linear decay, increase,
// extend, no early withdrawal, replay is a no-op. Expected numbers computed by hand (Python big ints):
// power = amount · (unlock − t) // MAXTIME, unlock = requested // WEEK · WEEK.
#include <gtest/gtest.h>

#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

constexpr std::uint64_t kAt = 1'700'000'000;
constexpr std::uint64_t kDay = 86400;

struct VeHanTest : ::testing::Test {
  TempDir dir;
  std::unique_ptr<Registry> reg = Registry::open(db_in(dir, "r.db"), test_config(), {5000, false}).value();
  Address owner = key_from_seed("locker").address();

  VeEvent ev(std::string id, VeEvent::Op op, uint256 amount, std::uint64_t unlock, std::uint64_t at) {
    return VeEvent{std::move(id), op, owner, amount, unlock, at};
  }
};

const uint256 kMillion("1000000000000000000000000");  // 10^24 wei = 1 000 000 HAN

}  // namespace

TEST_F(VeHanTest, CreateRoundsDownToWeekAndDecaysLinearly) {
  ASSERT_TRUE(reg->apply_ve_event(ev("0xaa:0", VeEvent::Op::create, kMillion, kAt + 365 * kDay, kAt)).ok());
  const VeLock lock = reg->ve_lock(owner).value();
  EXPECT_EQ(lock.unlock_time, 1'730'937'600u);  // 2862 weeks since epoch
  EXPECT_EQ(lock.unlock_time % kWeek, 0u);
  EXPECT_EQ(reg->ve_power(owner, kAt).value(), uint256("245256215119228817858954"));
  EXPECT_EQ(reg->ve_power(owner, kAt + 30 * kDay).value(), uint256("224708269913749365804160"));
  EXPECT_EQ(reg->ve_power(owner, lock.unlock_time - 1).value(), uint256("7927447995941146"));  // 10^24 // MAXTIME
  EXPECT_EQ(reg->ve_power(owner, lock.unlock_time).value(), 0);
  EXPECT_EQ(reg->ve_power(owner, kAt - 1).value(), 0);  // before the lock existed
}

TEST_F(VeHanTest, IncreaseAndExtend) {
  ASSERT_TRUE(reg->apply_ve_event(ev("c", VeEvent::Op::create, kMillion, kAt + 365 * kDay, kAt)).ok());
  const std::uint64_t t1 = kAt + 30 * kDay;
  ASSERT_TRUE(reg->apply_ve_event(ev("i", VeEvent::Op::increase_amount, uint256("500000000000000000000000"), 0, t1)).ok());
  EXPECT_EQ(reg->ve_power(owner, t1).value(), uint256("337062404870624048706240"));
  // Power before the increase is still the old lock's.
  EXPECT_EQ(reg->ve_power(owner, kAt).value(), uint256("245256215119228817858954"));
  // Extending to t1 + MAXTIME rounds down to 1828310400.
  ASSERT_TRUE(reg->apply_ve_event(ev("e", VeEvent::Op::extend, 0, t1 + kMaxTime, t1)).ok());
  EXPECT_EQ(reg->ve_lock(owner).value().unlock_time, 1'828'310'400u);
  EXPECT_EQ(reg->ve_power(owner, t1).value(), uint256("1494939117199391171993911"));
  // Not later, or beyond MAXTIME, is refused.
  EXPECT_EQ(reg->apply_ve_event(ev("e2", VeEvent::Op::extend, 0, 1'828'310'400u + kWeek - 1, t1)).error().code,
            "unlock_not_later");
  EXPECT_EQ(reg->apply_ve_event(ev("e3", VeEvent::Op::extend, 0, t1 + kMaxTime + kWeek, t1)).error().code,
            "unlock_too_far");
}

TEST_F(VeHanTest, RulesRefuseWhatCurveRefuses) {
  EXPECT_EQ(reg->apply_ve_event(ev("z", VeEvent::Op::create, 0, kAt + 365 * kDay, kAt)).error().code, "zero_amount");
  EXPECT_EQ(reg->apply_ve_event(ev("p", VeEvent::Op::create, kMillion, kAt + kDay, kAt)).error().code,
            "unlock_in_past");  // rounds down to before now
  EXPECT_EQ(reg->apply_ve_event(ev("f", VeEvent::Op::create, kMillion, kAt + kMaxTime + kWeek, kAt)).error().code,
            "unlock_too_far");
  EXPECT_EQ(reg->apply_ve_event(ev("t", VeEvent::Op::create, kMillion, ~std::uint64_t{0}, kAt)).error().code, "invalid_time");
  EXPECT_EQ(reg->apply_ve_event(ev("n", VeEvent::Op::increase_amount, kMillion, 0, kAt)).error().code, "no_lock");
  ASSERT_TRUE(reg->apply_ve_event(ev("c", VeEvent::Op::create, kMillion, kAt + 14 * kDay, kAt)).ok());
  EXPECT_EQ(reg->apply_ve_event(ev("c2", VeEvent::Op::create, kMillion, kAt + 28 * kDay, kAt)).error().code, "lock_exists");
  const std::uint64_t unlock = reg->ve_lock(owner).value().unlock_time;
  EXPECT_EQ(reg->apply_ve_event(ev("w", VeEvent::Op::withdraw, 0, 0, unlock - 1)).error().code, "lock_not_expired");
  EXPECT_EQ(reg->apply_ve_event(ev("i", VeEvent::Op::increase_amount, kMillion, 0, unlock)).error().code, "lock_expired");
  ASSERT_TRUE(reg->apply_ve_event(ev("w", VeEvent::Op::withdraw, 0, 0, unlock)).ok());
  EXPECT_EQ(reg->ve_lock(owner).value().amount, 0);
  EXPECT_EQ(reg->ve_power(owner, unlock - kDay).value() > 0, true);  // history keeps the past
  EXPECT_EQ(reg->apply_ve_event(ev("old", VeEvent::Op::create, kMillion, kAt + 365 * kDay, kAt)).error().code,
            "out_of_order");
}

TEST_F(VeHanTest, ReplayIsNoOpAndConflictingIdRefused) {
  const auto create = ev("0xtx:3", VeEvent::Op::create, kMillion, kAt + 365 * kDay, kAt);
  ASSERT_TRUE(reg->apply_ve_event(create).ok());
  ASSERT_TRUE(reg->apply_ve_event(create).ok());  // replay
  EXPECT_EQ(reg->ve_lock(owner).value().amount, kMillion);
  auto changed = create;
  changed.amount = kMillion * 2;
  EXPECT_EQ(reg->apply_ve_event(changed).error().code, "event_id_conflict");
  EXPECT_EQ(reg->ve_lock(owner).value().amount, kMillion);
}

TEST_F(VeHanTest, PowerAtAcceptanceIsRecordedInEligibility) {
  const Address contributor = owner;
  ASSERT_TRUE(reg->apply_ve_event(ev("c", VeEvent::Op::create, kMillion, kAt + 365 * kDay, kAt)).ok());
  const auto oracle = key_from_seed("oracle");
  const auto out = reserve_and_accept(*reg, make_request(1, oracle, reg->config().domain, contributor, kAt + 30 * kDay)).value();
  const auto records = reg->eligibility(contributor).value();
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].ve_power, uint256("224708269913749365804160"));
  EXPECT_EQ(records[0].lock_remaining_s, 1'730'937'600u - (kAt + 30 * kDay));
  EXPECT_EQ(records[0].days_since_tge, 30u);
  EXPECT_DOUBLE_EQ(out.weight, 0.8125 * 0.75);
}
