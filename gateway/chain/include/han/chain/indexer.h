// Mirrors chain events into the registry's ledgers (SPEC §6.1–6.2, issue 8): VeHanVault lock events and
// MotionCreditManager purchases, read with eth_getLogs up to `confirmations` below the head. Each event's
// id is "<transactionHash>:<logIndex>", so re-reading a range is a no-op in the ledgers; the cursor of the
// next unread block is kept in the registry.
#pragma once

#include <optional>

#include "han/chain/rpc_client.h"
#include "han/registry/registry.h"

namespace han::chain {

struct IndexerConfig {
  std::optional<Address> ve_vault;
  std::optional<Address> credit_manager;
  std::uint64_t confirmations = 1;  ///< 1: index up to the head itself
  std::uint64_t start_block = 0;    ///< where a new cursor starts (the contracts' deployment block)
};

struct IndexerReport {
  std::uint64_t from_block = 0;
  std::uint64_t to_block = 0;  ///< inclusive; from > to when nothing was new
  std::uint64_t ve_events = 0;
  std::uint64_t purchases = 0;
};

/// Reads the events since the cursor, applies them in chain order, then advances the cursor. Stops at the
/// first event the ledger refuses (its error names the event id); the cursor then stays before it.
Result<IndexerReport> index_chain_events(RpcClient& rpc, registry::Registry& registry, const IndexerConfig& config);

}  // namespace han::chain
