// End to end against a real local EVM (hardhat@2 node on a free loopback port): the contracts deployed with
// the library's transactions; a 2-of-3 oracle checkpoint published and verified by ProofRegistry; the
// verifyAttestation view on library-signed attestations; confirmation depth and fee-bumped replacement;
// VeHanVault and MotionCreditManager events mirrored into the registry's ledgers.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "chain_suite.h"
#include "han/chain/indexer.h"
#include "han/chain/proof_registry.h"
#include "han/chain/publisher.h"

namespace han::test {
namespace {

using registry::PublicationStatus;
using registry::testing::TempDir;

TEST_F(ChainE2E, QuorumCheckpointIsVerifiedAndAnchored) {
  TempDir dir;
  auto reg = registry_with(dir, 5, 1);
  auto cp = reg->make_checkpoint(now(), quorum_signer({0, 2})).value();
  ASSERT_EQ(cp.checkpoint.tree_size, 5u);
  chain::PublisherConfig pc;
  pc.confirmations = 1;
  auto pub = chain::Publisher::create(*reg, *g->rpc, g->publisher, pc).value();
  EXPECT_EQ(pub.publish(cp, now()).value(), PublicationStatus::confirmed);
  EXPECT_EQ(chain::anchored_root(*g->rpc, g->proof_registry, 5).value(), cp.checkpoint.root_hash);
  const auto anchors = chain::read_anchors(*g->rpc, g->proof_registry).value();
  ASSERT_FALSE(anchors.empty());
  EXPECT_EQ(anchors.back().root_hash, cp.checkpoint.root_hash);
  EXPECT_EQ(anchors.back().digest, cp.digest);  // the contract's EIP-712 digest equals the library's
  EXPECT_EQ(anchors.back().signers, 2u);
  EXPECT_EQ(anchors.back().submitter, g->publisher.address());
  auto stored = reg->publication(5).value();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->status, PublicationStatus::confirmed);
  EXPECT_EQ(stored->attempts.size(), 1u);
  const auto receipt = g->rpc->transaction_receipt(stored->tx_hash.value()).value().value();
  std::cout << "anchorCheckpoint, 2 of 3 signatures: " << receipt.gas_used << " gas\n";  // docs/chain.md
  // Publishing it again changes nothing and sends nothing.
  const auto nonce = g->rpc->transaction_count(g->publisher.address(), "latest").value();
  EXPECT_EQ(pub.publish(cp, now()).value(), PublicationStatus::confirmed);
  EXPECT_EQ(g->rpc->transaction_count(g->publisher.address(), "latest").value(), nonce);
}

TEST_F(ChainE2E, ContractRefusesTooFewSignersAndASecondRoot) {
  TempDir dir;
  auto reg = registry_with(dir, 3, 2);
  auto one_signer = reg->make_checkpoint(now(), quorum_signer({1})).value();
  chain::PublisherConfig pc;
  pc.confirmations = 1;
  auto pub = chain::Publisher::create(*reg, *g->rpc, g->publisher, pc).value();
  auto refused = pub.publish(one_signer, now());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, "publish_would_revert");
  EXPECT_FALSE(reg->publication(3).value()) << "a refused publication records nothing";

  // A fork: another log of the same size, properly signed, anchored first; ours is then refused.
  TempDir other_dir;
  auto other = registry_with(other_dir, 3, 3);
  auto other_cp = other->make_checkpoint(now(), quorum_signer({0, 1})).value();
  auto other_pub = chain::Publisher::create(*other, *g->rpc, g->publisher, pc).value();
  ASSERT_EQ(other_pub.publish(other_cp, now()).value(), PublicationStatus::confirmed);
  TempDir third_dir;
  auto third = registry_with(third_dir, 3, 4);
  auto third_cp = third->make_checkpoint(now(), quorum_signer({0, 1})).value();
  auto third_pub = chain::Publisher::create(*third, *g->rpc, g->publisher, pc).value();
  auto conflict = third_pub.publish(third_cp, now());
  ASSERT_FALSE(conflict.ok());
  EXPECT_EQ(conflict.error().code, "publish_would_revert");
  EXPECT_EQ(chain::anchored_root(*g->rpc, g->proof_registry, 3).value(), other_cp.checkpoint.root_hash);
}

TEST_F(ChainE2E, VerifyAttestationView) {
  TempDir dir;
  auto reg = registry_with(dir, 1, 5);
  const auto stored = reg->attestation_at(0).value().value();
  const auto& a = stored.attestation;
  const Bytes32 d = eip712::digest(a, config().domain);
  const Signature s0 = sign_digest(g->oracles[0], d), s1 = sign_digest(g->oracles[1], d);
  auto verify = [&](std::vector<Signature> sigs) {
    return chain::verify_attestation_onchain(*g->rpc, g->proof_registry, a, sigs).value();
  };
  EXPECT_TRUE(verify(stored.signatures));  // as the registry stored them (2 of 3)
  EXPECT_TRUE(verify({s1, s0}));
  EXPECT_FALSE(verify({s0})) << "one signer is below the quorum";
  EXPECT_FALSE(verify({s0, s0})) << "the same signer twice counts once";
  EXPECT_FALSE(verify({s0, sign_digest(g->outsider, d)})) << "a key outside the oracle set";

  // High s: s' = n − s with v flipped recovers the same key but breaks EIP-2.
  Signature high = s1;
  const uint256 n("0xFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFFEBAAEDCE6AF48A03BBFD25E8CD0364141");
  const uint256 s = from_be(ByteView(s1.bytes).subspan(32, 32));
  const auto flipped = to_be32(n - s);
  std::copy(flipped.bytes.begin(), flipped.bytes.end(), high.bytes.begin() + 32);
  high.bytes[64] = high.bytes[64] == 27 ? 28 : 27;
  EXPECT_FALSE(verify({s0, high}));
  Signature bad_v = s1;
  bad_v.bytes[64] = 29;
  EXPECT_FALSE(verify({s0, bad_v}));

  auto altered = a;
  altered.physics.mpjpe_micrometers += 1;
  EXPECT_FALSE(chain::verify_attestation_onchain(*g->rpc, g->proof_registry, altered, {s0, s1}).value());
}

TEST_F(ChainE2E, ConfirmationDepthAndFeeBumpedReplacement) {
  TempDir dir;
  auto reg = registry_with(dir, 7, 6);
  auto cp = reg->make_checkpoint(now(), quorum_signer({1, 2})).value();
  chain::PublisherConfig pc;
  pc.confirmations = 3;
  pc.resend_after = std::chrono::seconds(30);
  auto pub = chain::Publisher::create(*reg, *g->rpc, g->publisher, pc).value();
  set_automine(*g->rpc, false);
  const std::uint64_t t0 = now();
  EXPECT_EQ(pub.publish(cp, t0).value(), PublicationStatus::pending);
  EXPECT_EQ(pub.advance(7, t0 + 1).value(), PublicationStatus::pending);
  EXPECT_EQ(reg->publication(7).value()->attempts.size(), 1u) << "not stale yet: no replacement";
  EXPECT_EQ(pub.advance(7, t0 + 31).value(), PublicationStatus::pending);
  const auto p = reg->publication(7).value().value();
  ASSERT_EQ(p.attempts.size(), 2u);
  EXPECT_GT(p.attempts[1].max_fee, p.attempts[0].max_fee);
  EXPECT_GT(p.attempts[1].priority_fee, p.attempts[0].priority_fee);
  mine(*g->rpc);
  set_automine(*g->rpc, true);
  EXPECT_EQ(pub.advance(7, t0 + 32).value(), PublicationStatus::mined);
  mine(*g->rpc);
  EXPECT_EQ(pub.advance(7, t0 + 33).value(), PublicationStatus::mined);
  mine(*g->rpc);
  EXPECT_EQ(pub.advance(7, t0 + 34).value(), PublicationStatus::confirmed);
  const auto done = reg->publication(7).value().value();
  EXPECT_EQ(done.tx_hash, p.attempts[1].tx_hash) << "the replacement is the one mined";
  EXPECT_EQ(anchors_at(7), 1u);
}

TEST_F(ChainE2E, VeLockAndCreditPurchaseReachTheLedgers) {
  TempDir dir;
  auto reg = registry::Registry::open(dir.file("reg.db"), config()).value();
  auto& rpc = *g->rpc;
  PrivateKey user = PrivateKey::generate();
  fund(rpc, user.address());
  const uint256 han("1000000000000000000");  // 1 HAN = the credit price
  const uint256 amount = han * 5;
  transact_sig(rpc, g->deployer, g->token, "mint(address,uint256)", {addr_v(user.address()), uint_v(amount * 3)});
  transact_sig(rpc, user, g->token, "approve(address,uint256)", {addr_v(g->vault), uint_v(amount * 2)});
  transact_sig(rpc, user, g->token, "approve(address,uint256)", {addr_v(g->credits), uint_v(han * 3)});
  const std::uint64_t unlock = block_time(rpc) + 10 * registry::kWeek + 12345;
  transact(rpc, user, g->vault, "VeHanVault", "createLock", {uint_v(amount), uint_v(unlock)});
  transact(rpc, user, g->vault, "VeHanVault", "increaseAmount", {uint_v(amount)});
  transact(rpc, user, g->credits, "MotionCreditManager", "purchase", {uint_v(han * 3)});

  const chain::IndexerConfig ic{g->vault, g->credits, 1, 0};
  const auto report = chain::index_chain_events(rpc, *reg, ic).value();
  EXPECT_EQ(report.ve_events, 2u);
  EXPECT_EQ(report.purchases, 1u);
  const auto lock = reg->ve_lock(user.address()).value();
  EXPECT_EQ(lock.amount, amount * 2);
  EXPECT_EQ(lock.unlock_time, unlock / registry::kWeek * registry::kWeek);
  EXPECT_EQ(reg->contributor_totals(user.address()).value().credits_bought, 3u);

  // The ledger's figures equal the contracts' own views.
  const std::uint64_t t = block_time(rpc) + 3600;  // hardhat's block clock may run ahead of the wall clock
  auto power = chain::contract_function("VeHanVault", "powerAt").value();
  auto out = rpc.eth_call({std::nullopt, g->vault, power.encode_call({addr_v(user.address()), uint_v(t)}).value(), 0});
  EXPECT_EQ(abi::Int(reg->ve_power(user.address(), t).value()),
            std::get<abi::Int>(power.decode_output(out.value()).value().front().v));
  auto pools = chain::contract_function("MotionCreditManager", "poolTotals").value();
  auto pool_out = rpc.eth_call({std::nullopt, g->credits, pools.encode_call({}).value(), 0}).value();
  const auto onchain = std::get<std::vector<abi::AbiValue>>(pools.decode_output(pool_out).value().front().v);
  const auto ledger = reg->pool_totals().value();
  for (std::size_t i = 0; i < registry::kPoolCount; ++i)
    EXPECT_EQ(abi::Int(ledger[i]), std::get<abi::Int>(onchain[i].v)) << registry::pool_name(static_cast<registry::Pool>(i));

  // Nothing new: nothing applied. Re-reading everything from block 0 is a no-op in the ledgers.
  EXPECT_EQ(chain::index_chain_events(rpc, *reg, ic).value().ve_events, 0u);
  ASSERT_TRUE(reg->set_chain_cursor("indexer", 0).ok());
  EXPECT_TRUE(chain::index_chain_events(rpc, *reg, ic).ok());
  EXPECT_EQ(reg->ve_lock(user.address()).value().amount, amount * 2);
  EXPECT_EQ(reg->contributor_totals(user.address()).value().credits_bought, 3u);
}

/// eth_call from `from`: true when it reverts with the custom error `error_signature`.
bool reverts_with(const PrivateKey& from, const Address& to, std::string_view contract, std::string_view function,
                  const std::vector<abi::AbiValue>& args, std::string_view error_signature) {
  auto& rpc = *g->rpc;
  auto data = chain::contract_function(contract, function).value().encode_call(args).value();
  if (rpc.eth_call({from.address(), to, data, 0}).ok()) return false;
  const auto sel = abi::selector(error_signature);
  const auto& got = rpc.last_error_data();
  return got.size() >= 4 && std::equal(sel.begin(), sel.end(), got.begin());
}

TEST_F(ChainE2E, ContractsRefuseWhatTheLedgersRefuse) {
  auto& rpc = *g->rpc;
  PrivateKey user = PrivateKey::generate();
  fund(rpc, user.address());
  const uint256 han("1000000000000000000");
  transact_sig(rpc, g->deployer, g->token, "mint(address,uint256)", {addr_v(user.address()), uint_v(han * 10)});
  transact_sig(rpc, user, g->token, "approve(address,uint256)", {addr_v(g->vault), uint_v(han * 10)});
  const std::uint64_t t = block_time(rpc);
  EXPECT_TRUE(reverts_with(user, g->vault, "VeHanVault", "createLock", {uint_v(han), uint_v(t + 5 * 365 * 86400)},
                           "UnlockTooFar()"));
  EXPECT_TRUE(reverts_with(user, g->vault, "VeHanVault", "createLock", {uint_v(0), uint_v(t + 3 * registry::kWeek)},
                           "ZeroAmount()"));
  transact(rpc, user, g->vault, "VeHanVault", "createLock", {uint_v(han), uint_v(t + 3 * registry::kWeek)});
  EXPECT_TRUE(reverts_with(user, g->vault, "VeHanVault", "withdraw", {}, "LockNotExpired()"));
  EXPECT_TRUE(reverts_with(user, g->vault, "VeHanVault", "createLock", {uint_v(han), uint_v(t + 4 * registry::kWeek)},
                           "LockExists()"));
  EXPECT_TRUE(reverts_with(user, g->vault, "VeHanVault", "extendLock", {uint_v(t + registry::kWeek)},
                           "UnlockNotLater()"));
  EXPECT_TRUE(reverts_with(user, g->credits, "MotionCreditManager", "purchase", {uint_v(han + 1)},
                           "NotWholeCredits(uint256,uint256)"));

  const Address elig = deploy(rpc, g->deployer, "EligibilityRegistry", {addr_v(g->publisher.address())},
                              chain::constructor_inputs("EligibilityRegistry").value());
  const std::vector<abi::AbiValue> record = {uint_v(3), abi::AbiValue::bytes(Bytes(32, 0xab)), uint_v(1000), uint_v(5)};
  EXPECT_TRUE(reverts_with(user, elig, "EligibilityRegistry", "recordEpoch", record, "NotPublisher()"));
  transact(rpc, g->publisher, elig, "EligibilityRegistry", "recordEpoch", record);
  EXPECT_TRUE(reverts_with(g->publisher, elig, "EligibilityRegistry", "recordEpoch", record, "AlreadyRecorded(uint64)"));
}

TEST_F(ChainE2E, RewardVaultClaimsRevert) {
  auto& rpc = *g->rpc;
  const Address vault = deploy(rpc, g->deployer, "RewardVault");
  auto claim = chain::contract_function("RewardVault", "claim").value();
  auto r = rpc.eth_call({g->deployer.address(), vault, claim.encode_call({uint_v(0)}).value(), 0});
  ASSERT_FALSE(r.ok());
  const auto sel = abi::selector("ClaimsDisabled()");
  ASSERT_GE(rpc.last_error_data().size(), 4u);
  EXPECT_TRUE(std::equal(sel.begin(), sel.end(), rpc.last_error_data().begin()));
}

}  // namespace
}  // namespace han::test
