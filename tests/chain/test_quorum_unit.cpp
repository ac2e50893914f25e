// The quorum pieces on their own (no chain, no server): registry::check_quorum against every way a
// signature can fail to count, the [quorum] config and its environment overrides, and a co-signer's copy
// of the log (torn tail dropped, append survives a reopen).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include "cosign_log.h"
#include "han/eip712/hash.h"
#include "han/gateway/config.h"
#include "han/registry/merkle.h"
#include "han/registry/quorum.h"
#include "registry_fixture.h"

namespace han::test {
namespace {

using registry::SignerStatus;

struct Keys {
  PrivateKey k[4] = {PrivateKey::generate(), PrivateKey::generate(), PrivateKey::generate(), PrivateKey::generate()};
  registry::OracleSet set() const { return {{k[0].address(), k[1].address(), k[2].address()}, 2}; }
};

TEST(QuorumCheck, CountsOnlyDistinctMembersWithValidSignatures) {
  Keys keys;
  const Bytes32 d = keccak256(std::string_view("digest"));
  const auto set = keys.set();
  EXPECT_TRUE(registry::require_quorum(d, {sign_digest(keys.k[0], d), sign_digest(keys.k[2], d)}, set).ok());
  EXPECT_EQ(registry::require_quorum(d, {sign_digest(keys.k[0], d)}, set).error().code, "quorum_not_met");

  const auto twice = registry::check_quorum(d, {sign_digest(keys.k[1], d), sign_digest(keys.k[1], d)}, set);
  EXPECT_FALSE(twice.met());
  EXPECT_EQ(twice.each[1].status, SignerStatus::duplicate);

  const auto outsider = registry::require_quorum(
      d, {sign_digest(keys.k[0], d), sign_digest(keys.k[1], d), sign_digest(keys.k[3], d)}, set);
  EXPECT_EQ(outsider.error().code, "signer_not_oracle") << "an outsider is refused even beside a quorum";
  EXPECT_EQ(outsider.error().field, "signatures[2]");

  Signature high_s = sign_digest(keys.k[0], d);  // s → n − s, v flipped: the same signer, malleated
  static const std::uint8_t n[32] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                     0xFF, 0xFF, 0xFF, 0xFF, 0xFE, 0xBA, 0xAE, 0xDC, 0xE6, 0xAF, 0x48,
                                     0xA0, 0x3B, 0xBF, 0xD2, 0x5E, 0x8C, 0xD0, 0x36, 0x41, 0x41};
  int borrow = 0;
  for (int i = 31; i >= 0; --i) {
    const int v = n[i] - high_s.bytes[32 + i] - borrow;
    borrow = v < 0;
    high_s.bytes[32 + i] = static_cast<std::uint8_t>(v + (borrow ? 256 : 0));
  }
  high_s.bytes[64] = high_s.bytes[64] == 27 ? 28 : 27;
  EXPECT_EQ(registry::check_quorum(d, {high_s}, set).each[0].status, SignerStatus::bad_signature);
  EXPECT_EQ(registry::check_quorum(keccak256(std::string_view("other")), {sign_digest(keys.k[0], d)}, set)
                .each[0].status,
            SignerStatus::not_oracle)
      << "a signature over another digest recovers to some other key";

  EXPECT_EQ(registry::check_oracle_set({{keys.k[0].address(), keys.k[0].address()}, 1}).error().code, "invalid_oracle_set");
  EXPECT_EQ(registry::check_oracle_set({{keys.k[0].address()}, 2}).error().field, "quorum");
}

TEST(QuorumConfig, ReadsTheSectionAndItsOverrides) {
  Keys keys;
  const std::string a0 = keys.k[0].address().checksummed(), a1 = keys.k[1].address().checksummed();
  auto c = gateway::parse_gateway_config("[quorum]\nm = 2\noracles = [\"" + a0 + "\", \"" + a1 +
                                             "\"]\ncosigners = [{url = \"http://127.0.0.1:9\", key_file = \"/k\"}]\n",
                                         {});
  ASSERT_TRUE(c.ok()) << c.error().detail;
  EXPECT_EQ(c->quorum.m, 2u);
  EXPECT_EQ(c->quorum.oracles.size(), 2u);
  EXPECT_EQ(c->quorum.cosigners.at(0).key_file, "/k");
  auto env = gateway::parse_gateway_config("", {{"HAN_QUORUM_M", "2"},
                                                {"HAN_QUORUM_ORACLES", "[\"" + a0 + "\", \"" + a1 + "\"]"},
                                                {"HAN_QUORUM_COSIGNERS", "[{url = \"http://h:1\", key_file = \"/x\"}]"}});
  ASSERT_TRUE(env.ok()) << env.error().detail;
  EXPECT_EQ(env->quorum.cosigners.at(0).url, "http://h:1");
  // m beyond the set, too few co-signers, an unknown key inside a co-signer: refused, naming the key.
  EXPECT_EQ(gateway::parse_gateway_config("[quorum]\nm = 3\noracles = [\"" + a0 + "\", \"" + a1 + "\"]\n", {})
                .error().field, "quorum.m");
  EXPECT_EQ(gateway::parse_gateway_config("[quorum]\nm = 2\noracles = [\"" + a0 + "\", \"" + a1 + "\"]\n", {})
                .error().field, "quorum.cosigners");
  EXPECT_EQ(gateway::parse_gateway_config("[quorum]\ncosigners = [{url = \"http://h:1\", key = \"/x\"}]\n", {})
                .error().field, "quorum.cosigners[0].key");
}

TEST(CosignLog, AppendsDurablyAndDropsATornTail) {
  registry::testing::TempDir dir;
  const std::string path = dir.file("leaves.bin");
  std::vector<Bytes32> leaves;
  for (int i = 0; i < 5; ++i) leaves.push_back(keccak256(std::string_view("leaf" + std::to_string(i))));
  {
    auto log = gateway::CosignLog::open(path).value();
    ASSERT_TRUE(log->append({leaves[0], leaves[1], leaves[2]}).ok());
  }
  {  // a crash mid-append: 10 bytes of a fourth leaf
    const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND);
    ASSERT_EQ(::write(fd, leaves[3].bytes.data(), 10), 10);
    ::close(fd);
  }
  auto log = gateway::CosignLog::open(path).value();
  ASSERT_EQ(log->size(), 3u);
  EXPECT_EQ(log->leaf(2), leaves[2]);
  ASSERT_TRUE(log->append({leaves[3], leaves[4]}).ok());
  // The root over held + proposed leaves is the RFC 6962 root (RootAccumulator is checked against the vectors).
  registry::merkle::RootAccumulator acc;
  for (const auto& l : leaves) acc.push(registry::merkle::leaf_hash(l.view()));
  EXPECT_EQ(log->root_with(3, {leaves[3], leaves[4]}), acc.root());
  EXPECT_EQ(gateway::CosignLog::open(path).value()->root_with(5, {}), acc.root());
}

// root_with keeps the subtrees of every leaf held (a checkpoint extends the tree: no rehash of the whole
// log per proposal); after every append and every reopen, from the full size and from any prefix, the root
// is the one a fresh tree over the same leaves gives.
TEST(CosignLog, RootOverHeldAndProposedLeavesMatchesAFreshTreeAtEverySize) {
  registry::testing::TempDir dir;
  const std::string path = dir.file("leaves.bin");
  std::vector<Bytes32> leaves;
  for (int i = 0; i < 12; ++i) leaves.push_back(keccak256(std::string_view("leaf" + std::to_string(i))));
  const auto fresh_root = [&](std::size_t n) {
    registry::merkle::RootAccumulator acc;
    for (std::size_t i = 0; i < n; ++i) acc.push(registry::merkle::leaf_hash(leaves[i].view()));
    return acc.root();
  };
  const auto check = [&](const gateway::CosignLog& log) {
    const std::size_t held = log.size();
    for (std::size_t size = 0; size <= held; ++size) {
      for (std::size_t more = 0; size + more <= leaves.size(); more += 3) {
        const std::vector<Bytes32> extra(leaves.begin() + static_cast<std::ptrdiff_t>(size),
                                         leaves.begin() + static_cast<std::ptrdiff_t>(size + more));
        EXPECT_EQ(log.root_with(size, extra), fresh_root(size + more)) << "held " << held << " size " << size << " more " << more;
      }
    }
  };
  std::size_t at = 0;
  for (std::size_t step : {1, 2, 4, 3}) {
    auto log = gateway::CosignLog::open(path).value();
    ASSERT_EQ(log->size(), at);
    check(*log);
    ASSERT_TRUE(log->append({leaves.begin() + static_cast<std::ptrdiff_t>(at),
                             leaves.begin() + static_cast<std::ptrdiff_t>(at + step)}).ok());
    at += step;
    check(*log);
  }
}

}  // namespace
}  // namespace han::test
