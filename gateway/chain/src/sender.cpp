#include "han/chain/sender.h"

#include <algorithm>
#include <thread>

namespace han::chain {

Result<Fees> suggest_fees(RpcClient& rpc, const FeePolicy& policy) {
  auto history = rpc.fee_history(5, 50);
  if (!history) return history.error();
  std::vector<uint256> tips = history->priority_fees;
  std::sort(tips.begin(), tips.end());
  uint256 tip = tips.empty() ? uint256(0) : tips[tips.size() / 2];
  tip = std::max(tip, policy.min_priority_fee);
  return Fees{history->next_base_fee * policy.base_fee_multiplier + tip, tip};
}

Fees bumped_fees(const Fees& previous, const Fees& fresh, const FeePolicy& policy) {
  auto raise = [&](const uint256& v) { return v + (v * policy.bump_percent + 99) / 100; };  // rounded up
  Fees out{std::max(raise(previous.max_fee), fresh.max_fee), std::max(raise(previous.priority_fee), fresh.priority_fee)};
  out.max_fee = std::max(out.max_fee, out.priority_fee);
  return out;
}

Result<tx::SignedTransaction> build_signed(RpcClient& rpc, const PrivateKey& key, const uint256& chain_id,
                                           const TxIntent& intent, std::uint64_t nonce, const Fees& fees,
                                           const FeePolicy& policy) {
  auto gas = rpc.estimate_gas({key.address(), intent.to, intent.data, intent.value});
  if (!gas) return gas.error();
  tx::Eip1559Transaction t;
  t.chain_id = chain_id;
  t.nonce = nonce;
  t.max_priority_fee_per_gas = fees.priority_fee;
  t.max_fee_per_gas = fees.max_fee;
  t.gas_limit = *gas + *gas * policy.gas_margin_percent / 100;
  t.to = intent.to;
  t.value = intent.value;
  t.data = intent.data;
  return tx::sign(t, key);
}

Result<std::optional<Receipt>> wait_for_receipt(RpcClient& rpc, const Bytes32& tx_hash,
                                                std::chrono::milliseconds timeout, std::chrono::milliseconds poll) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto r = rpc.transaction_receipt(tx_hash);
    if (!r || r->has_value()) return r;
    if (std::chrono::steady_clock::now() >= deadline) return std::optional<Receipt>();
    std::this_thread::sleep_for(poll);
  }
}

Result<Receipt> send_and_wait(RpcClient& rpc, const PrivateKey& key, const TxIntent& intent,
                              std::chrono::milliseconds timeout, const FeePolicy& policy) {
  auto chain_id = rpc.chain_id();
  if (!chain_id) return chain_id.error();
  auto nonce = rpc.transaction_count(key.address(), "pending");
  if (!nonce) return nonce.error();
  auto fees = suggest_fees(rpc, policy);
  if (!fees) return fees.error();
  auto signed_tx = build_signed(rpc, key, *chain_id, intent, *nonce, *fees, policy);
  if (!signed_tx) return signed_tx.error();
  auto hash = rpc.send_raw_transaction(signed_tx->raw());
  if (!hash) return hash.error();
  auto receipt = wait_for_receipt(rpc, *hash, timeout);
  if (!receipt) return receipt.error();
  if (!receipt->has_value()) return make_error("tx_timeout", "no receipt for " + hash->hex(), "tx");
  if (!(*receipt)->success) return make_error("tx_reverted", "transaction " + hash->hex() + " reverted", "tx");
  return std::move(**receipt);
}

}  // namespace han::chain
