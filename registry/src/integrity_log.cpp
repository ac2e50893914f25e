// Integrity: the Merkle log, checkpoints, attestations and acknowledged appends.
#include <bit>
#include <set>

#include "codec.h"
#include "han/registry/merkle.h"
#include "integrity_checks.h"
#include "log_store.h"
#include "signing_record.h"

namespace han::registry::integrity {

namespace {

std::set<std::uint64_t> checkpoint_sizes(sql::Db& db) {
  std::set<std::uint64_t> sizes;
  auto& st = db.q("SELECT tree_size FROM checkpoints");
  while (st.step()) sizes.insert(st.u64(0));
  return sizes;
}

// Every stored node at `level` must be the hash of its two children one level down, and exactly
// size >> level of them must exist.
void check_level(sql::Db& db, unsigned level, std::uint64_t size, Findings& f) {
  const std::string name = "log_nodes level " + std::to_string(level);
  auto& count = db.q("SELECT COUNT(*) FROM log_nodes WHERE level = ?1", level);
  count.step();
  const std::uint64_t have = count.u64(0);
  count.reset();
  if (have != (size >> level)) f.fail(name, "has " + std::to_string(have) + " nodes, expected " + std::to_string(size >> level));
  if (level == 0) return;
  auto& parents = db.q("SELECT idx, hash FROM log_nodes WHERE level = ?1 ORDER BY idx", level);
  // A textually different query, so the cached statement is not the one `parents` is stepping.
  auto& children = db.q("SELECT idx, hash FROM log_nodes WHERE level = ?1 + 0 ORDER BY idx", level - 1);
  while (parents.step()) {
    const std::uint64_t i = parents.u64(0);
    if (!children.step() || children.u64(0) != 2 * i) return f.fail(name, "missing left child of " + std::to_string(i));
    const Bytes32 left = children.b32(1);
    if (!children.step() || children.u64(0) != 2 * i + 1) return f.fail(name, "missing right child of " + std::to_string(i));
    if (merkle::node_hash(left, children.b32(1)) != parents.b32(1)) f.fail(name, "node " + std::to_string(i) + " is wrong");
  }
}

}  // namespace

std::map<std::uint64_t, Bytes32> check_log(sql::Db& db, Findings& f, std::uint64_t& size) {
  const auto sizes = checkpoint_sizes(db);
  std::map<std::uint64_t, Bytes32> roots;
  if (sizes.count(0)) roots[0] = merkle::empty_root();
  merkle::RootAccumulator acc;
  auto& leaves = db.q("SELECT idx, digest, leaf_hash FROM log_leaves ORDER BY idx");
  auto& level0 = db.q("SELECT idx, hash FROM log_nodes WHERE level = 0 ORDER BY idx");
  while (leaves.step()) {
    const std::uint64_t i = leaves.u64(0);
    if (i != acc.size()) f.fail("log_leaves", "index " + std::to_string(i) + " out of sequence");
    const Bytes32 lh = merkle::leaf_hash(leaves.b32(1).view());
    if (lh != leaves.b32(2)) f.fail("log_leaves", "leaf hash of " + std::to_string(i) + " is wrong");
    if (!level0.step() || level0.u64(0) != i || level0.b32(1) != lh) {
      f.fail("log_nodes level 0", "leaf node " + std::to_string(i) + " missing or wrong");
    }
    acc.push(lh);
    if (sizes.count(acc.size())) roots[acc.size()] = acc.root();
  }
  size = acc.size();
  for (unsigned level = 0; level < 64 && (size >> level) > 0; ++level) check_level(db, level, size, f);
  auto& extra = db.q("SELECT COUNT(*) FROM log_nodes WHERE level >= ?1", static_cast<unsigned>(std::bit_width(size)));
  extra.step();
  if (extra.i64(0) != 0) f.fail("log_nodes", "nodes beyond the tree height");
  extra.reset();
  if (size > 0 && merkle::root(size, log_store::nodes(db)) != acc.root()) {
    f.fail("log_root", "root from stored nodes differs from the root recomputed from leaves");
  }
  return roots;
}

void check_checkpoints(sql::Db& db, const eip712::Domain& domain, const std::map<std::uint64_t, Bytes32>& roots,
                       Findings& f) {
  auto& st = db.q("SELECT tree_size, root_hash, timestamp, digest, signatures FROM checkpoints ORDER BY tree_size");
  auto& rec = db.q("SELECT digest FROM signing_record WHERE kind = 'checkpoint' AND subject = ?1");
  while (st.step()) {
    const eip712::LogCheckpoint cp{st.u64(0), st.b32(1), st.u64(2)};
    const std::string name = "checkpoint " + std::to_string(cp.tree_size);
    auto root = roots.find(cp.tree_size);
    if (root == roots.end()) {
      f.fail(name, "is beyond the log");
      continue;
    }
    if (root->second != cp.root_hash) f.fail(name, "root differs from the recomputed root");
    const Bytes32 digest = eip712::digest(cp, domain);
    if (digest != st.b32(3)) f.fail(name, "stored digest differs from the recomputed digest");
    for (const auto& sig : signatures_col(st, 4)) {
      if (!recover_signer(digest, sig)) f.fail(name, "signature does not recover");
    }
    rec.reset();
    rec.bind(1, signing::checkpoint_subject(cp.tree_size));
    if (!rec.step() || rec.b32(0) != digest) f.fail(name, "no matching signing record");
  }
}

}  // namespace han::registry::integrity
