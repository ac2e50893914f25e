// Internal: Motion Credit ledger (SPEC §6.2): purchases, pool routing, per-epoch capacity.
#pragma once

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::credits {

/// Epoch index of time t, counted from TGE (times before TGE count as epoch 0).
std::uint64_t epoch_of(const LedgerConfig& cfg, std::uint64_t t);
/// Splits `amount` by basis points, flooring each share; the remainder goes to the pool with the most bps
/// (the first such) so that the shares sum to `amount` exactly.
std::array<uint256, kPoolCount> route(const uint256& amount, const std::array<std::uint32_t, kPoolCount>& bps);

CapacityState capacity(sql::Db& db, const LedgerConfig& cfg, const Address& contributor, std::uint64_t epoch);
/// Uses one unit of the contributor's capacity for the epoch if any is left; false when over capacity.
bool try_use(sql::Db& db, const LedgerConfig& cfg, const Address& contributor, std::uint64_t epoch);
ContributorTotals totals(sql::Db& db, const Address& contributor);

}  // namespace han::registry::credits
