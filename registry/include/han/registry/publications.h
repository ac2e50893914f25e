// What the checkpoint publisher (gateway/chain) keeps so that a crash never double-publishes or forgets:
// one publication per tree size, every signed transaction recorded before it is sent, the sender's next
// nonce, and the chain indexer's block cursors.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/uint256.h"

namespace han::registry {

/// pending: sent (or about to be); mined: in a block; confirmed: the configured depth below the head;
/// reverted: mined with status 0 (not retried).
enum class PublicationStatus : std::uint8_t { pending, mined, confirmed, reverted };
std::string_view publication_status_name(PublicationStatus s);

/// One signed transaction of a publication (the first or a fee-bumped replacement with the same nonce).
struct PublicationAttempt {
  Bytes32 tx_hash;
  Bytes raw;  ///< what eth_sendRawTransaction takes; re-sent as is after a restart
  uint256 max_fee = 0;
  uint256 priority_fee = 0;
  std::uint64_t created_at = 0;
};

struct Publication {
  std::uint64_t tree_size = 0;
  Bytes32 digest;  ///< the LogCheckpoint digest being anchored
  Address sender;
  std::uint64_t nonce = 0;
  PublicationStatus status = PublicationStatus::pending;
  std::optional<Bytes32> tx_hash;  ///< the attempt that was mined
  std::optional<std::uint64_t> block_number;
  std::vector<PublicationAttempt> attempts;  ///< oldest first
};

}  // namespace han::registry
