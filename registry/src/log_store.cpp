#include "log_store.h"

namespace han::registry::log_store {

namespace {
constexpr const char* kGetNode = "SELECT hash FROM log_nodes WHERE level = ?1 AND idx = ?2";
constexpr const char* kPutNode = "INSERT INTO log_nodes(level, idx, hash) VALUES(?1, ?2, ?3)";

Bytes32 get_node(sql::Db& db, unsigned level, std::uint64_t index) {
  auto& st = db.q(kGetNode, level, index);
  if (!st.step()) throw sql::DbFailure{make_error("db_corrupt", "log node missing")};
  Bytes32 h = st.b32(0);
  st.reset();
  return h;
}
}  // namespace

std::uint64_t size(sql::Db& db) {
  auto& st = db.q("SELECT COALESCE(MAX(idx) + 1, 0) FROM log_leaves");
  st.step();
  const std::uint64_t n = st.u64(0);
  st.reset();
  return n;
}

std::uint64_t append(sql::Db& db, const Bytes32& digest) {
  const std::uint64_t index = size(db);
  Bytes32 hash = merkle::leaf_hash(digest.view());
  db.q("INSERT INTO log_leaves(idx, digest, leaf_hash) VALUES(?1, ?2, ?3)", index, digest, hash).run();
  db.q(kPutNode, 0u, index, hash).run();
  // Each trailing 1 bit of the index completes a subtree one level up.
  unsigned level = 0;
  for (std::uint64_t i = index; i & 1; i >>= 1, ++level) {
    hash = merkle::node_hash(get_node(db, level, i - 1), hash);
    db.q(kPutNode, level + 1, i >> 1, hash).run();
  }
  return index;
}

merkle::NodeSource nodes(sql::Db& db) {
  return [&db](unsigned level, std::uint64_t index) { return get_node(db, level, index); };
}

std::optional<Bytes32> leaf_digest(sql::Db& db, std::uint64_t index) {
  auto& st = db.q("SELECT digest FROM log_leaves WHERE idx = ?1", index);
  if (!st.step()) return std::nullopt;
  Bytes32 d = st.b32(0);
  st.reset();
  return d;
}

}  // namespace han::registry::log_store
