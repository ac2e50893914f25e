// The proof documents of `hanctl log prove` and of GET /v1/log/proof/{inclusion,consistency}: one
// function each, so the CLI and the API can never drift apart. `hanctl log verify` reads them back.
#pragma once

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "han/registry/registry.h"

namespace han::gateway {

/// {type:"inclusion", leaf_index, tree_size, leaf_hash, root, proof[]} at `size` (default: current).
Result<nlohmann::json> inclusion_proof_json(const registry::Registry& reg, std::uint64_t index,
                                            std::optional<std::uint64_t> size = std::nullopt);
/// {type:"consistency", size1, size2, root1, root2, proof[]}.
Result<nlohmann::json> consistency_proof_json(const registry::Registry& reg, std::uint64_t from, std::uint64_t to);

}  // namespace han::gateway
