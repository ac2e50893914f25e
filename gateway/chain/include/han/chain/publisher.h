// Publishes signed LogCheckpoints to ProofRegistry with EIP-1559 transactions the library signs, so that
// a crash at any moment never double-publishes or forgets (SPEC §8, issue 8):
// - every signed transaction is recorded in the registry (pending) before it is sent; a restart re-sends
//   the recorded bytes, never a second nonce;
// - the nonce is the larger of the registry's next nonce and the node's pending count, so it survives
//   restarts and other users of the key;
// - a transaction without a receipt after `resend_after` is replaced with the same nonce and bumped fees;
// - a publication is mined once a receipt exists and confirmed `confirmations` blocks deep; a reorg that
//   drops the receipt moves it back to pending.
// It only ever calls anchorCheckpoint: there is no claim transaction anywhere in the gateway.
//
// Error codes: those of RpcClient and the registry, plus chain_id_mismatch, contract_mismatch (the registry's
// EIP-712 domain names another chain or contract), publish_would_revert (eth_estimateGas refused: nothing
// was recorded or sent), nonce_consumed (the nonce was used by a transaction not ours), publish_timeout.
#pragma once

#include <chrono>

#include "han/chain/rpc_client.h"
#include "han/chain/sender.h"
#include "han/registry/registry.h"

namespace han::chain {

struct PublisherConfig {
  std::uint64_t confirmations = 2;  ///< 1: the block holding the receipt is enough
  FeePolicy fees;
  std::chrono::milliseconds resend_after{30000};
  unsigned max_attempts = 8;
  std::chrono::milliseconds poll{250};
};

class Publisher {
 public:
  /// Checks that the node's chain id and the registry's domain agree (the contract verifies against it).
  static Result<Publisher> create(registry::Registry& registry, RpcClient& rpc, const PrivateKey& key,
                                  PublisherConfig config);

  /// Starts publishing `checkpoint` (or resumes the publication of its tree size) and advances it once.
  Result<registry::PublicationStatus> publish(const registry::StoredCheckpoint& checkpoint, std::uint64_t now);
  /// One step: re-send if unknown, look for receipts, replace when stale, confirm when deep enough.
  Result<registry::PublicationStatus> advance(std::uint64_t tree_size, std::uint64_t now);
  /// advance() until confirmed or reverted, or `publish_timeout`.
  Result<registry::PublicationStatus> wait_final(std::uint64_t tree_size, std::chrono::milliseconds timeout);
  /// Advances every unfinished publication once (what a restarted process does first).
  Status resume(std::uint64_t now);

 private:
  Publisher(registry::Registry& registry, RpcClient& rpc, const PrivateKey& key, PublisherConfig config,
            uint256 chain_id);
  Result<registry::PublicationStatus> settle(const registry::Publication& p, const Receipt& receipt, std::uint64_t now);
  Status replace(const registry::Publication& p, std::uint64_t now);

  registry::Registry* registry_;
  RpcClient* rpc_;
  const PrivateKey* key_;
  PublisherConfig config_;
  uint256 chain_id_;
};

}  // namespace han::chain
