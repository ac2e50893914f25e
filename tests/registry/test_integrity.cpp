// The integrity checker notices tampering: a changed node, a removed leaf, a changed pool total,
// a ve_history edit, a capacity overrun, and an acknowledged append that is missing.
#include <gtest/gtest.h>

#include "han/registry/integrity.h"
#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

struct IntegrityTest : ::testing::Test {
  TempDir dir;
  std::string path = db_in(dir, "r.db");
  std::vector<AckedAppend> acked;

  void SetUp() override {
    const RegistryConfig cfg = test_config();
    auto reg = Registry::open(path, cfg, {5000, false}).value();
    const auto oracle = key_from_seed("oracle");
    const Address who = key_from_seed("who").address();
    ASSERT_TRUE(reg->purchase_credits({"p", who, uint256("5000000000000000000"), kTge + 1}).ok());
    ASSERT_TRUE(reg->apply_ve_event({"v", VeEvent::Op::create, who, uint256("1000"), kTge + 200 * 86400, kTge}).ok());
    for (std::uint64_t i = 0; i < 9; ++i) {
      auto out = reserve_and_accept(*reg, make_request(i, oracle, cfg.domain, who, kTge + 10)).value();
      acked.push_back({out.stored.log_index, out.stored.attestation.episode_hash});
    }
    auto signer = [&](const Bytes32& d) -> Result<std::vector<Signature>> { return std::vector<Signature>{sign_digest(oracle, d)}; };
    ASSERT_TRUE(reg->make_checkpoint(kTge + 20, signer).ok());
  }

  // Edits the file behind the registry's back, with foreign keys off like a careless operator would.
  void tamper(const char* sql) { exec_raw(path, sql); }

  bool fails_with(const std::string& needle) {
    const auto report = check_integrity(path, acked).value();
    for (const auto& f : report.failures) {
      if (f.find(needle) != std::string::npos) return true;
    }
    ADD_FAILURE() << "no failure mentions '" << needle << "'; got " << report.failures.size();
    return false;
  }
};

}  // namespace

TEST_F(IntegrityTest, CleanDatabasePasses) {
  const auto report = check_integrity(path, acked).value();
  EXPECT_TRUE(report.ok()) << report.failures.front();
  EXPECT_EQ(report.log_size, 9u);
}

TEST_F(IntegrityTest, DetectsChangedNode) {
  tamper("UPDATE log_nodes SET hash = zeroblob(32) WHERE level = 1 AND idx = 2");
  EXPECT_TRUE(fails_with("log_nodes level 1"));
}

TEST_F(IntegrityTest, DetectsChangedLeafAndCheckpointRoot) {
  tamper("UPDATE log_leaves SET digest = zeroblob(32) WHERE idx = 4");
  EXPECT_TRUE(fails_with("log_leaves"));
  EXPECT_TRUE(fails_with("checkpoint 9"));
  EXPECT_TRUE(fails_with("attestation"));
}

TEST_F(IntegrityTest, DetectsMissingAckedAppend) {
  tamper("DELETE FROM attestations WHERE log_index = 8");
  EXPECT_TRUE(fails_with("acked append 8"));
  EXPECT_TRUE(fails_with("counts"));
}

TEST_F(IntegrityTest, DetectsLedgerDrift) {
  tamper("UPDATE pool_totals SET total = '1' WHERE pool = 'compute'");
  EXPECT_TRUE(fails_with("pool_totals"));
}

TEST_F(IntegrityTest, DetectsVeHanAndCapacityDrift) {
  tamper("UPDATE ve_locks SET amount = '999999'; UPDATE epoch_capacity SET used = 99");
  EXPECT_TRUE(fails_with("ve_locks"));
  EXPECT_TRUE(fails_with("used exceeds"));
}
