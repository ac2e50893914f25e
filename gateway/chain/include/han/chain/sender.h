// EIP-1559 transactions signed by the library (eip712/transaction.h): fee suggestion from eth_feeHistory,
// fee bumps for replacements, gas estimation, and a send-and-wait used for deployment and one-off calls.
//
// Error codes: those of RpcClient, plus tx_reverted (a receipt with status 0), tx_timeout, chain_id_mismatch.
#pragma once

#include <chrono>
#include <optional>

#include "han/chain/rpc_client.h"
#include "han/eip712/transaction.h"

namespace han::chain {

struct FeePolicy {
  uint256 min_priority_fee = 1'000'000'000;  ///< 1 gwei floor for the tip
  unsigned base_fee_multiplier = 2;          ///< maxFee = multiplier · next base fee + tip (room for rises)
  unsigned bump_percent = 25;                ///< a replacement raises both fees by at least this (nodes need ≥ 10)
  unsigned gas_margin_percent = 20;          ///< gas limit = estimate · (100 + margin) / 100
};

struct Fees {
  uint256 max_fee = 0;
  uint256 priority_fee = 0;
  bool operator==(const Fees&) const = default;
};

/// Fees for a new transaction from the last blocks' base fee and median tips.
Result<Fees> suggest_fees(RpcClient& rpc, const FeePolicy& policy);
/// Fees for a replacement of `previous`: each raised by bump_percent, and never below `fresh`.
Fees bumped_fees(const Fees& previous, const Fees& fresh, const FeePolicy& policy);

struct TxIntent {
  std::optional<Address> to;  ///< nullopt: contract creation
  Bytes data;
  uint256 value = 0;
};

/// Estimates gas (eth_estimateGas: a call that would revert fails here, before anything is signed) and signs.
Result<tx::SignedTransaction> build_signed(RpcClient& rpc, const PrivateKey& key, const uint256& chain_id,
                                           const TxIntent& intent, std::uint64_t nonce, const Fees& fees,
                                           const FeePolicy& policy);

/// Polls for the receipt until `timeout`; nullopt when none came.
Result<std::optional<Receipt>> wait_for_receipt(RpcClient& rpc, const Bytes32& tx_hash,
                                                std::chrono::milliseconds timeout,
                                                std::chrono::milliseconds poll = std::chrono::milliseconds(100));

/// Builds with the pending nonce, sends and waits for a successful receipt (deployment, tests, one-offs).
Result<Receipt> send_and_wait(RpcClient& rpc, const PrivateKey& key, const TxIntent& intent,
                              std::chrono::milliseconds timeout = std::chrono::milliseconds(30000),
                              const FeePolicy& policy = {});

}  // namespace han::chain
