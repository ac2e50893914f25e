// Registry: reads of the verifiable log (roots, proofs, entries) at any past size.
#include "log_store.h"
#include "registry_impl.h"

namespace han::registry {

namespace {
Result<std::uint64_t> resolve_size(sql::Db& db, std::optional<std::uint64_t> size) {
  const std::uint64_t current = log_store::size(db);
  if (!size) return current;
  if (*size > current) return make_error("size_out_of_range", "tree size is beyond the current log", "size");
  return *size;
}
}  // namespace

Result<std::uint64_t> Registry::log_size() const {
  return impl_->read([](sql::Db& db) -> Result<std::uint64_t> { return log_store::size(db); });
}

Result<Bytes32> Registry::log_root(std::optional<std::uint64_t> size) const {
  return impl_->read([&](sql::Db& db) -> Result<Bytes32> {
    auto n = resolve_size(db, size);
    if (!n) return n.error();
    return merkle::root(*n, log_store::nodes(db));
  });
}

Result<InclusionProof> Registry::inclusion_proof(std::uint64_t index, std::optional<std::uint64_t> size) const {
  return impl_->read([&](sql::Db& db) -> Result<InclusionProof> {
    auto n = resolve_size(db, size);
    if (!n) return n.error();
    if (index >= *n) return make_error("index_out_of_range", "leaf index must be below the tree size", "index");
    const auto nodes = log_store::nodes(db);
    return InclusionProof{index, *n, nodes(0, index), merkle::inclusion_proof(index, *n, nodes)};
  });
}

Result<std::vector<Bytes32>> Registry::consistency_proof(std::uint64_t from, std::uint64_t to) const {
  return impl_->read([&](sql::Db& db) -> Result<std::vector<Bytes32>> {
    auto n = resolve_size(db, to);
    if (!n) return n.error();
    if (from == 0) return make_error("invalid_sizes", "consistency from an empty tree is not defined", "from");
    if (from > to) return make_error("invalid_sizes", "from must not exceed to", "from");
    return merkle::consistency_proof(from, to, log_store::nodes(db));
  });
}

Result<std::vector<Bytes32>> Registry::log_entries(std::uint64_t start, std::uint64_t count) const {
  // Bound as signed 64-bit: a count past 2^63 would read as LIMIT -1 (no limit), a start past it as negative.
  if (count > kMaxLogEntries)
    return make_error("invalid_count", "at most " + std::to_string(kMaxLogEntries) + " entries per call", "count");
  if (start > std::uint64_t{1} << 62) return std::vector<Bytes32>{};  // no log is that long
  return impl_->read([&](sql::Db& db) -> Result<std::vector<Bytes32>> {
    std::vector<Bytes32> out;
    auto& st = db.q("SELECT digest FROM log_leaves WHERE idx >= ?1 ORDER BY idx LIMIT ?2", start, count);
    while (st.step()) out.push_back(st.b32(0));
    return out;
  });
}

}  // namespace han::registry
