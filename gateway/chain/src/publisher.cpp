#include "han/chain/publisher.h"

#include <thread>

#include "han/chain/proof_registry.h"

namespace han::chain {

using registry::Publication;
using registry::PublicationAttempt;
using registry::PublicationStatus;

namespace {

std::uint64_t unix_now() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

PublicationAttempt attempt_of(const tx::SignedTransaction& t, std::uint64_t now) {
  return {t.hash(), t.raw(), t.tx.max_fee_per_gas, t.tx.max_priority_fee_per_gas, now};
}

bool is_final(PublicationStatus s) { return s == PublicationStatus::confirmed || s == PublicationStatus::reverted; }

}  // namespace

Result<Publisher> Publisher::create(registry::Registry& registry, RpcClient& rpc, const PrivateKey& key,
                                    PublisherConfig config) {
  auto chain_id = rpc.chain_id();
  if (!chain_id) return chain_id.error();
  const auto& domain = registry.config().domain;
  if (*chain_id != domain.chain_id)
    return make_error("chain_id_mismatch", "the node's chain id " + to_decimal(*chain_id) +
                                               " differs from the registry's domain chainId " +
                                               to_decimal(domain.chain_id), "rpc");
  if (domain.verifying_contract.is_zero())
    return make_error("contract_mismatch", "the registry's domain names no ProofRegistry", "verifyingContract");
  if (config.confirmations == 0) config.confirmations = 1;
  return Publisher(registry, rpc, key, config, *chain_id);
}

Publisher::Publisher(registry::Registry& registry, RpcClient& rpc, const PrivateKey& key, PublisherConfig config,
                     uint256 chain_id)
    : registry_(&registry), rpc_(&rpc), key_(&key), config_(config), chain_id_(chain_id) {}

Result<PublicationStatus> Publisher::publish(const registry::StoredCheckpoint& c, std::uint64_t now) {
  auto existing = registry_->publication(c.checkpoint.tree_size);
  if (!existing) return existing.error();
  if (*existing) return advance(c.checkpoint.tree_size, now);

  auto data = anchor_checkpoint_call(c);
  if (!data) return data.error();
  const Address sender = key_->address();
  auto stored_nonce = registry_->next_nonce(sender);
  auto chain_nonce = rpc_->transaction_count(sender, "pending");
  auto fees = suggest_fees(*rpc_, config_.fees);
  if (!stored_nonce) return stored_nonce.error();
  if (!chain_nonce) return chain_nonce.error();
  if (!fees) return fees.error();
  const std::uint64_t nonce = std::max(stored_nonce->value_or(0), *chain_nonce);
  const TxIntent intent{registry_->config().domain.verifying_contract, *data, 0};
  auto signed_tx = build_signed(*rpc_, *key_, chain_id_, intent, nonce, *fees, config_.fees);
  if (!signed_tx) {
    if (signed_tx.error().code != "rpc_error") return signed_tx.error();
    return make_error("publish_would_revert", signed_tx.error().detail, "checkpoint");
  }
  Publication p{c.checkpoint.tree_size, c.digest, sender, nonce, PublicationStatus::pending, {}, {},
                {attempt_of(*signed_tx, now)}};
  if (auto s = registry_->begin_publication(p); !s) return s.error();  // recorded before it leaves
  (void)rpc_->send_raw_transaction(signed_tx->raw());  // if this is lost, advance() sends the recorded bytes
  return advance(c.checkpoint.tree_size, now);
}

Result<PublicationStatus> Publisher::advance(std::uint64_t tree_size, std::uint64_t now) {
  auto found = registry_->publication(tree_size);
  if (!found) return found.error();
  if (!*found) return make_error("unknown_publication", "nothing published for this tree size", "tree_size");
  const Publication& p = **found;
  if (is_final(p.status)) return p.status;
  for (auto it = p.attempts.rbegin(); it != p.attempts.rend(); ++it) {
    auto receipt = rpc_->transaction_receipt(it->tx_hash);
    if (!receipt) return receipt.error();
    if (*receipt) return settle(p, **receipt, now);
  }
  if (p.status == PublicationStatus::mined) {  // its receipt is gone: a reorg
    if (auto s = registry_->set_publication_status(tree_size, PublicationStatus::pending, {}, {}, now); !s)
      return s.error();
  }
  auto mined_nonce = rpc_->transaction_count(p.sender, "latest");
  if (!mined_nonce) return mined_nonce.error();
  if (*mined_nonce > p.nonce)
    return make_error("nonce_consumed", "nonce " + std::to_string(p.nonce) + " was used by another transaction",
                      "nonce");
  const PublicationAttempt& newest = p.attempts.back();
  if (now >= newest.created_at + static_cast<std::uint64_t>(config_.resend_after.count() / 1000) &&
      p.attempts.size() < config_.max_attempts) {
    if (auto s = replace(p, now); !s) return s.error();
  } else {
    (void)rpc_->send_raw_transaction(newest.raw);  // a node that knows it answers an error: harmless
  }
  return PublicationStatus::pending;
}

Result<PublicationStatus> Publisher::settle(const Publication& p, const Receipt& receipt, std::uint64_t now) {
  PublicationStatus status = PublicationStatus::reverted;
  if (receipt.success) {
    auto head = rpc_->block_number();
    if (!head) return head.error();
    const bool deep = *head + 1 >= receipt.block_number + config_.confirmations;
    status = deep ? PublicationStatus::confirmed : PublicationStatus::mined;
  }
  if (status != p.status || p.tx_hash != receipt.transaction_hash) {
    if (auto s = registry_->set_publication_status(p.tree_size, status, receipt.transaction_hash,
                                                   receipt.block_number, now);
        !s)
      return s.error();
  }
  return status;
}

Status Publisher::replace(const Publication& p, std::uint64_t now) {
  const PublicationAttempt& newest = p.attempts.back();
  auto fresh = suggest_fees(*rpc_, config_.fees);
  if (!fresh) return fresh.error();
  const Fees fees = bumped_fees({newest.max_fee, newest.priority_fee}, *fresh, config_.fees);
  auto previous = tx::decode_signed(newest.raw);
  if (!previous) return previous.error();
  tx::Eip1559Transaction t = previous->tx;  // same nonce, call and gas limit
  t.max_fee_per_gas = fees.max_fee;
  t.max_priority_fee_per_gas = fees.priority_fee;
  const auto replacement = tx::sign(t, *key_);
  if (auto s = registry_->add_publication_attempt(p.tree_size, attempt_of(replacement, now)); !s) return s;
  (void)rpc_->send_raw_transaction(replacement.raw());  // the next advance() looks for every attempt's receipt
  return ok_status();
}

Result<PublicationStatus> Publisher::wait_final(std::uint64_t tree_size, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto status = advance(tree_size, unix_now());
    if (!status || is_final(*status)) return status;
    if (std::chrono::steady_clock::now() >= deadline)
      return make_error("publish_timeout", "tree size " + std::to_string(tree_size) + " is still " +
                                               std::string(registry::publication_status_name(*status)), "tree_size");
    std::this_thread::sleep_for(config_.poll);
  }
}

Status Publisher::resume(std::uint64_t now) {
  auto open = registry_->unfinished_publications();
  if (!open) return open.error();
  for (const auto& p : *open) {
    if (auto s = advance(p.tree_size, now); !s) return s.error();
  }
  return ok_status();
}

}  // namespace han::chain
