// The RFC 6962 vectors of shared/reference (transparency-dev/merkle) reproduced by registry/merkle.h, and
// the strict verifiers' negative cases (tampered proofs, wrong sizes, non-32-byte hashes, size 0).
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "han/eip712/hash.h"
#include "han/registry/merkle.h"

using namespace han;
using namespace han::registry;
using nlohmann::json;

namespace {

json vectors() {
  std::ifstream in(std::string(HAN_REFERENCE_DIR) + "/vectors/rfc6962_merkle_vectors.json");
  return json::parse(in);
}

Bytes hexb(const std::string& s) { return from_hex("0x" + s).value(); }
std::string hexs(const Bytes32& b) { return b.hex().substr(2); }

std::vector<Bytes> proof_of(const json& j) {
  std::vector<Bytes> out;
  for (const auto& p : j) out.push_back(hexb(p.get<std::string>()));
  return out;
}

// The perfect-subtree source over the eight vector leaves, built level by level.
struct MemoryTree {
  std::vector<std::vector<Bytes32>> levels;
  explicit MemoryTree(const std::vector<Bytes32>& leaves) {
    levels.push_back(leaves);
    while (levels.back().size() > 1) {
      std::vector<Bytes32> up;
      for (std::size_t i = 0; i + 1 < levels.back().size(); i += 2) up.push_back(merkle::node_hash(levels.back()[i], levels.back()[i + 1]));
      levels.push_back(up);
    }
  }
  merkle::NodeSource source() const {
    return [this](unsigned level, std::uint64_t index) { return levels.at(level).at(index); };
  }
};

MemoryTree vector_tree(const json& v) {
  std::vector<Bytes32> leaves;
  for (const auto& d : v["leaf_inputs_hex"]) leaves.push_back(merkle::leaf_hash(hexb(d.get<std::string>())));
  return MemoryTree(leaves);
}

Bytes flip(Bytes b, std::size_t byte = 0) {
  b[byte] ^= 0x01;
  return b;
}

}  // namespace

TEST(MerkleVectors, HasherVectors) {
  const json v = vectors();
  for (const auto& hv : v["hasher_vectors"]) {
    const std::string op = hv["op"];
    std::string got;
    auto ascii = [](const json& s) {
      const std::string t = s.get<std::string>();
      return Bytes(t.begin(), t.end());
    };
    if (op == "empty_root") got = hexs(merkle::empty_root());
    if (op == "leaf_hash") got = hexs(merkle::leaf_hash(ascii(hv["input_ascii"])));
    if (op == "node_hash") {
      const Bytes l = ascii(hv["left_ascii"]), r = ascii(hv["right_ascii"]);
      // node_hash takes 32-byte children; the vector hashes arbitrary bytes, so build it the same way.
      Bytes buf{0x01};
      buf.insert(buf.end(), l.begin(), l.end());
      buf.insert(buf.end(), r.begin(), r.end());
      got = hexs(sha256(buf));
    }
    EXPECT_EQ(got, hv["want"].get<std::string>()) << op;
  }
}

TEST(MerkleVectors, LeafHashesAndRootsBySize) {
  const json v = vectors();
  const MemoryTree tree = vector_tree(v);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(hexs(tree.levels[0][i]), v["leaf_hashes"][i].get<std::string>());
  for (const auto& [size, want] : v["all_roots_by_size"].items()) {
    merkle::RootAccumulator acc;
    for (std::uint64_t i = 0; i < std::stoull(size); ++i) acc.push(tree.levels[0][i]);
    EXPECT_EQ(hexs(merkle::root(std::stoull(size), tree.source())), want.get<std::string>()) << size;
    EXPECT_EQ(hexs(acc.root()), want.get<std::string>()) << size;
  }
  const auto& levels = v["copied"]["node_hashes_by_level"];
  for (std::size_t l = 0; l < levels.size(); ++l) {
    for (std::size_t i = 0; i < levels[l].size(); ++i) EXPECT_EQ(hexs(tree.levels[l][i]), levels[l][i].get<std::string>());
  }
}

TEST(MerkleVectors, AllInclusionProofsProducedAndVerified) {
  const json v = vectors();
  const MemoryTree tree = vector_tree(v);
  ASSERT_EQ(v["all_inclusion_proofs"].size(), 36u);
  for (const auto& c : v["all_inclusion_proofs"]) {
    const std::uint64_t index = c["leaf_index"], size = c["tree_size"];
    const auto want = proof_of(c["proof"]);
    EXPECT_EQ(merkle::to_bytes(merkle::inclusion_proof(index, size, tree.source())), want) << index << "/" << size;
    EXPECT_TRUE(merkle::verify_inclusion(index, size, hexb(c["leaf_hash"]), want, hexb(c["root"])).ok());
  }
  for (const auto& c : v["copied"]["inclusion"]) {
    const std::uint64_t index = c["leaf_index"], size = c["tree_size"];
    EXPECT_EQ(merkle::to_bytes(merkle::inclusion_proof(index, size, tree.source())), proof_of(c["proof"]));
  }
}

TEST(MerkleVectors, AllConsistencyProofsProducedAndVerified) {
  const json v = vectors();
  const MemoryTree tree = vector_tree(v);
  ASSERT_EQ(v["all_consistency_proofs"].size(), 36u);
  for (const auto& c : v["all_consistency_proofs"]) {
    const std::uint64_t m = c["size1"], n = c["size2"];
    const auto want = proof_of(c["proof"]);
    EXPECT_EQ(merkle::to_bytes(merkle::consistency_proof(m, n, tree.source())), want) << m << "->" << n;
    EXPECT_TRUE(merkle::verify_consistency(m, n, want, hexb(c["root1"]), hexb(c["root2"])).ok()) << m << "->" << n;
  }
  for (const auto& c : v["copied"]["consistency"]) {
    EXPECT_EQ(merkle::to_bytes(merkle::consistency_proof(c["size1"], c["size2"], tree.source())), proof_of(c["proof"]));
  }
}

// Every way transparency-dev corrupts an inclusion proof must be refused.
TEST(MerkleVectors, TamperedInclusionProofsRefused) {
  const json v = vectors();
  int checked = 0;
  for (const auto& c : v["all_inclusion_proofs"]) {
    const std::uint64_t index = c["leaf_index"], size = c["tree_size"];
    const Bytes leaf = hexb(c["leaf_hash"]), root = hexb(c["root"]);
    const auto proof = proof_of(c["proof"]);
    auto refused = [&](std::uint64_t i, std::uint64_t s, const Bytes& l, const std::vector<Bytes>& p, const Bytes& r) {
      ++checked;
      return !merkle::verify_inclusion(i, s, l, p, r).ok();
    };
    EXPECT_TRUE(refused(index, size, flip(leaf), proof, root));
    EXPECT_TRUE(refused(index, size, leaf, proof, flip(root)));
    EXPECT_TRUE(refused(index + 1, size, leaf, proof, root));
    if (index > 0) {
      EXPECT_TRUE(refused(index - 1, size, leaf, proof, root));
    }
    // A smaller tree that no longer holds the leaf.
    EXPECT_TRUE(refused(index, index, leaf, proof, root));
    for (std::size_t i = 0; i < proof.size(); ++i) {
      auto p = proof;
      p[i] = flip(p[i], 31);
      EXPECT_TRUE(refused(index, size, leaf, p, root));
    }
    auto longer = proof;
    longer.push_back(leaf);
    EXPECT_TRUE(refused(index, size, leaf, longer, root));
    auto front = proof;
    front.insert(front.begin(), leaf);
    EXPECT_TRUE(refused(index, size, leaf, front, root));
    if (!proof.empty()) {
      auto shorter = proof;
      shorter.pop_back();
      EXPECT_TRUE(refused(index, size, leaf, shorter, root));
      auto odd = proof;
      odd[0].push_back(0);  // 33 bytes
      EXPECT_EQ(merkle::verify_inclusion(index, size, leaf, odd, root).error().code, "invalid_hash_length");
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(MerkleVectors, TamperedConsistencyProofsRefused) {
  const json v = vectors();
  for (const auto& c : v["all_consistency_proofs"]) {
    const std::uint64_t m = c["size1"], n = c["size2"];
    const Bytes r1 = hexb(c["root1"]), r2 = hexb(c["root2"]);
    const auto proof = proof_of(c["proof"]);
    EXPECT_FALSE(merkle::verify_consistency(m, n, proof, flip(r1), r2).ok());
    EXPECT_FALSE(merkle::verify_consistency(m, n, proof, r1, flip(r2)).ok());
    for (std::size_t i = 0; i < proof.size(); ++i) {
      auto p = proof;
      p[i] = flip(p[i], 7);
      EXPECT_FALSE(merkle::verify_consistency(m, n, p, r1, r2).ok()) << m << "->" << n;
    }
    auto longer = proof;
    longer.push_back(r1);
    EXPECT_FALSE(merkle::verify_consistency(m, n, longer, r1, r2).ok());
    if (!proof.empty()) {
      auto shorter = proof;
      shorter.pop_back();
      EXPECT_FALSE(merkle::verify_consistency(m, n, shorter, r1, r2).ok());
    }
    if (m < n) {
      EXPECT_FALSE(merkle::verify_consistency(n, m, proof, r2, r1).ok());
    }
  }
}

// The strict rules (upstream probes empty-root-and-leaf, sizes-are-equal-zero, equal sizes with a proof).
TEST(MerkleVectors, StrictRules) {
  const json v = vectors();
  const Bytes r1 = hexb(v["all_roots_by_size"]["1"]), r2 = hexb(v["all_roots_by_size"]["2"]);
  const Bytes empty = hexb(v["all_roots_by_size"]["0"]);
  EXPECT_EQ(merkle::verify_consistency(0, 0, {}, empty, empty).error().code, "invalid_sizes");
  EXPECT_EQ(merkle::verify_consistency(0, 1, {}, empty, r1).error().code, "invalid_sizes");
  EXPECT_EQ(merkle::verify_consistency(0, 1, {r1}, empty, r1).error().code, "invalid_sizes");
  EXPECT_TRUE(merkle::verify_consistency(1, 1, {}, r1, r1).ok());
  EXPECT_EQ(merkle::verify_consistency(1, 1, {r1}, r1, r1).error().code, "wrong_proof_size");
  EXPECT_EQ(merkle::verify_consistency(1, 1, {}, r1, r2).error().code, "root_mismatch");
  // Non-32-byte placeholders are refused even where upstream would only compare them.
  EXPECT_EQ(merkle::verify_consistency(1, 1, {}, Bytes{1, 2}, Bytes{1, 2}).error().code, "invalid_hash_length");
  EXPECT_EQ(merkle::verify_inclusion(0, 1, Bytes(31, 0), {}, r1).error().code, "invalid_hash_length");
  EXPECT_EQ(merkle::verify_inclusion(0, 0, r1, {}, r1).error().code, "index_out_of_range");
  EXPECT_EQ(merkle::verify_inclusion(1, 1, r1, {}, r1).error().code, "index_out_of_range");
  EXPECT_EQ(merkle::verify_consistency(1, 2, {}, r1, r2).error().code, "wrong_proof_size");
}
