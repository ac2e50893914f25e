// Internal: the Merkle log in SQLite. Leaves in log_leaves; every complete subtree hash in
// log_nodes(level, idx), so an append writes O(log n) nodes and any root or proof at any past size reads
// O(log n) nodes.
#pragma once

#include <cstdint>

#include "han/registry/merkle.h"
#include "db.h"

namespace han::registry::log_store {

std::uint64_t size(sql::Db& db);
/// Appends leaf data `digest` (must not be in the log yet) and returns its index.
std::uint64_t append(sql::Db& db, const Bytes32& digest);
/// Reads stored subtree hashes; a missing node is db_corrupt.
merkle::NodeSource nodes(sql::Db& db);
/// Leaf data at an index, if present.
std::optional<Bytes32> leaf_digest(sql::Db& db, std::uint64_t index);

}  // namespace han::registry::log_store
