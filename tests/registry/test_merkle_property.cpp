// Property test: random trees up to 10 000 leaves; proofs at random sizes from registry/merkle.h (over a
// perfect-subtree store filled append by append, as the database does) against the independent recursive
// RFC 6962 reference in registry_fixture.h, and both accepted by the strict verifiers.
#include <random>

#include <gtest/gtest.h>

#include "han/registry/merkle.h"
#include "registry_fixture.h"

using namespace han;
using namespace han::registry;
namespace rfc = han::registry::testing::rfc;

namespace {

// Stores complete subtrees exactly as log_store.cpp does (trailing one bits complete a parent).
struct AppendOnlyStore {
  std::vector<std::vector<Bytes32>> levels;
  void append(const Bytes32& leaf) {
    if (levels.empty()) levels.emplace_back();
    Bytes32 h = leaf;
    std::uint64_t i = levels[0].size();
    levels[0].push_back(h);
    for (unsigned level = 0; i & 1; i >>= 1, ++level) {
      h = merkle::node_hash(levels[level][i - 1], h);
      if (levels.size() <= level + 1) levels.emplace_back();
      levels[level + 1].push_back(h);
    }
  }
  merkle::NodeSource source() const {
    return [this](unsigned level, std::uint64_t index) { return levels.at(level).at(index); };
  }
};

}  // namespace

TEST(MerkleProperty, RandomTreesAgreeWithReference) {
  std::mt19937_64 rng(20261213);
  for (std::size_t total : {1u, 2u, 3u, 7u, 64u, 65u, 1000u, 4097u, 10000u}) {
    AppendOnlyStore store;
    std::vector<Bytes32> leaves;
    for (std::size_t i = 0; i < total; ++i) {
      Bytes data(1 + rng() % 40);
      for (auto& b : data) b = static_cast<std::uint8_t>(rng());
      leaves.push_back(rfc::leaf(data));
      store.append(leaves.back());
    }
    const int trials = total > 1000 ? 12 : 40;
    for (int t = 0; t < trials; ++t) {
      const std::uint64_t n = 1 + rng() % total;
      const Bytes32 root = rfc::mth(leaves, 0, n);
      ASSERT_EQ(merkle::root(n, store.source()), root) << n;

      const std::uint64_t index = rng() % n;
      std::vector<Bytes32> want;
      rfc::path(leaves, index, 0, n, want);
      const auto got = merkle::inclusion_proof(index, n, store.source());
      ASSERT_EQ(got, want) << index << "/" << n;
      ASSERT_TRUE(merkle::verify_inclusion(index, n, leaves[index].view(), merkle::to_bytes(got), root.view()).ok());

      const std::uint64_t m = 1 + rng() % n;
      std::vector<Bytes32> cwant;
      rfc::subproof(leaves, m, 0, n, true, cwant);
      const auto cgot = merkle::consistency_proof(m, n, store.source());
      ASSERT_EQ(cgot, cwant) << m << "->" << n;
      const Bytes32 root_m = rfc::mth(leaves, 0, m);
      ASSERT_TRUE(merkle::verify_consistency(m, n, merkle::to_bytes(cgot), root_m.view(), root.view()).ok())
          << m << "->" << n;
      if (m < n) {
        // A proof for another old size must not pass.
        ASSERT_FALSE(merkle::verify_consistency(m, n, merkle::to_bytes(cgot), root.view(), root.view()).ok());
      }
    }
    merkle::RootAccumulator acc;
    for (const auto& l : leaves) acc.push(l);
    EXPECT_EQ(acc.root(), rfc::mth(leaves, 0, total));
  }
}
