// The log in the database: accepted episodes become leaves; roots and proofs at past sizes match the
// reference; checkpoints are signed once per size; the signing record refuses a second digest; a
// duplicate or a failing acceptance records nothing new.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <limits>

#include "han/registry/integrity.h"
#include "han/registry/merkle.h"
#include "han/registry/proof_document.h"
#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

struct LogTest : ::testing::Test {
  TempDir dir;
  RegistryConfig cfg = test_config();
  PrivateKey oracle = key_from_seed("oracle");
  Address contributor = key_from_seed("contributor").address();
  std::unique_ptr<Registry> reg = Registry::open(db_in(dir, "r.db"), cfg, {5000, false}).value();

  Signer signer() {
    return [this](const Bytes32& d) -> Result<std::vector<Signature>> { return std::vector<Signature>{sign_digest(oracle, d)}; };
  }
  AcceptOutcome accept(std::uint64_t i, std::uint64_t t = kTge + 1000) {
    return reserve_and_accept(*reg, make_request(i, oracle, cfg.domain, contributor, t)).value();
  }
};

}  // namespace

TEST_F(LogTest, RootsAndProofsAtPastSizesMatchReference) {
  std::vector<Bytes32> leaves;
  for (std::uint64_t i = 0; i < 70; ++i) {
    const auto out = accept(i);
    EXPECT_EQ(out.stored.log_index, i);
    leaves.push_back(merkle::leaf_hash(out.stored.digest.view()));
  }
  EXPECT_EQ(reg->log_size().value(), 70u);
  EXPECT_EQ(reg->log_root(0).value(), merkle::empty_root());
  for (std::uint64_t n : {1u, 2u, 5u, 32u, 33u, 69u, 70u}) {
    const Bytes32 root = rfc::mth(leaves, 0, n);
    EXPECT_EQ(reg->log_root(n).value(), root);
    for (std::uint64_t i : {std::uint64_t{0}, n / 2, n - 1}) {
      const auto p = reg->inclusion_proof(i, n).value();
      EXPECT_TRUE(merkle::verify_inclusion(i, n, p.leaf_hash.view(), merkle::to_bytes(p.proof), root.view()).ok());
    }
    for (std::uint64_t m : {std::uint64_t{1}, (n + 1) / 2, n}) {
      const auto c = reg->consistency_proof(m, n).value();
      EXPECT_TRUE(merkle::verify_consistency(m, n, merkle::to_bytes(c), rfc::mth(leaves, 0, m).view(), root.view()).ok());
    }
  }
  EXPECT_EQ(reg->log_root(71).error().code, "size_out_of_range");
  EXPECT_EQ(reg->inclusion_proof(70).error().code, "index_out_of_range");
  EXPECT_EQ(reg->consistency_proof(0, 5).error().code, "invalid_sizes");
  EXPECT_EQ(reg->log_entries(68, 10).value().size(), 2u);
}

// Review defect: count was bound as a signed 64-bit LIMIT, so a count past 2^63 read as LIMIT -1 (the whole log).
TEST_F(LogTest, LogEntriesRefusesAnUnboundedCount) {
  for (std::uint64_t i = 0; i < 3; ++i) accept(i);
  for (std::uint64_t count : {~std::uint64_t{0}, (std::uint64_t{1} << 63) + 1, kMaxLogEntries + 1}) {
    const auto r = reg->log_entries(0, count);
    ASSERT_FALSE(r.ok()) << count;
    EXPECT_EQ(r.error().code, "invalid_count");
    EXPECT_EQ(r.error().field, "count");
  }
  EXPECT_EQ(reg->log_entries(0, kMaxLogEntries).value().size(), 3u);
  EXPECT_EQ(reg->log_entries(1, 1).value().size(), 1u);
  EXPECT_TRUE(reg->log_entries((std::uint64_t{1} << 63) + 1, 10).value().empty());  // not read as a negative start
}

TEST_F(LogTest, DuplicateReturnsStoredAttestationAndRecordsNothing) {
  const auto first = accept(1);
  // Same episodeHash again, signed at another time: its digest cannot be reserved (one digest per
  // episode, ever), and acceptance answers the stored attestation.
  const auto later = make_request(1, oracle, cfg.domain, contributor, kTge + 5000);
  EXPECT_EQ(reg->reserve_signing(SigningKind::attestation, later.attestation.episode_hash.view(),
                                 eip712::digest(later.attestation, cfg.domain), kTge + 5000)
                .error()
                .code,
            "signing_conflict");
  const auto again = reg->accept_episode(later).value();
  EXPECT_TRUE(again.duplicate);
  EXPECT_EQ(again.stored.digest, first.stored.digest);
  EXPECT_EQ(again.stored.signatures, first.stored.signatures);
  EXPECT_EQ(reg->log_size().value(), 1u);
  EXPECT_EQ(reg->eligibility(contributor).value().size(), 1u);
  EXPECT_EQ(reg->capacity(contributor, kTge + 1000).value().used, 1u);
}

// Find-or-reserve is one step: the first reservation (with its message) is what every later call gets,
// whatever digest, timestamp and message that call brings.
TEST_F(LogTest, FindOrReserveReturnsTheFirstReservationWithItsMessage) {
  const Bytes32 subject = keccak256(std::string_view("an episode"));
  const Bytes32 mine = keccak256(std::string_view("mine")), theirs = keccak256(std::string_view("theirs"));
  const auto first =
      reg->find_or_reserve_signing(SigningKind::attestation, subject.view(), mine, kTge + 1, "{\"n\":0.25}").value();
  EXPECT_TRUE(first.fresh);
  const auto second =
      reg->find_or_reserve_signing(SigningKind::attestation, subject.view(), theirs, kTge + 9, "{\"n\":0.5}").value();
  EXPECT_FALSE(second.fresh);
  EXPECT_EQ(second.digest, mine);
  EXPECT_EQ(second.timestamp, kTge + 1);
  EXPECT_EQ(second.message, "{\"n\":0.25}");
  EXPECT_EQ(reg->signing_reservation(SigningKind::attestation, subject.view()).value()->message, "{\"n\":0.25}");
}

TEST_F(LogTest, SigningRecordRefusesSecondDigestAndAcceptanceLeavesNoTrace) {
  const auto req = make_request(7, oracle, cfg.domain, contributor, kTge + 1000);
  const ByteView subject = req.attestation.episode_hash.view();
  const Bytes32 other = keccak256(std::string_view("another digest"));
  const auto first = reg->reserve_signing(SigningKind::attestation, subject, other, kTge + 1).value();
  EXPECT_TRUE(first.fresh);
  EXPECT_TRUE(first.signatures.empty());
  // The same digest again: the same reservation, not a new one; another digest is refused.
  const auto again = reg->reserve_signing(SigningKind::attestation, subject, other, kTge + 99).value();
  EXPECT_FALSE(again.fresh);
  EXPECT_EQ(again.timestamp, kTge + 1);
  EXPECT_EQ(reg->reserve_signing(SigningKind::attestation, subject, keccak256(std::string_view("x")), kTge + 1)
                .error()
                .code,
            "signing_conflict");
  const auto sig = sign_digest(oracle, other);
  EXPECT_EQ(reg->record_signature(SigningKind::attestation, subject, other, {sig}).value(), std::vector<Signature>{sig});
  EXPECT_EQ(reg->signing_reservation(SigningKind::attestation, subject).value()->signatures, std::vector<Signature>{sig});
  const auto refused = reg->accept_episode(req);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, "signing_conflict");
  EXPECT_EQ(reg->log_size().value(), 0u);
  EXPECT_EQ(reg->capacity(contributor, kTge + 1000).value().used, 0u);
  EXPECT_FALSE(reg->find_attestation(req.attestation.episode_hash).value().has_value());
  EXPECT_TRUE(reg->eligibility(contributor).value().empty());
}

TEST_F(LogTest, AcceptanceNeedsAReservation) {
  const auto req = make_request(8, oracle, cfg.domain, contributor, kTge + 1000);
  EXPECT_EQ(reg->accept_episode(req).error().code, "not_reserved");
  EXPECT_EQ(reg->record_signature(SigningKind::attestation, req.attestation.episode_hash.view(),
                                  eip712::digest(req.attestation, cfg.domain), req.signatures)
                .error()
                .code,
            "not_reserved");
  EXPECT_EQ(reg->log_size().value(), 0u);
  EXPECT_TRUE(reserve_and_accept(*reg, req).ok());
  EXPECT_EQ(reg->log_size().value(), 1u);
}

TEST_F(LogTest, InterruptedCheckpointIsResumedWithItsTimestamp) {
  accept(0);
  auto failing = [](const Bytes32&) -> Result<std::vector<Signature>> { return make_error("keystore_locked", "no key"); };
  EXPECT_EQ(reg->make_checkpoint(kTge + 500, failing).error().code, "keystore_locked");
  int calls = 0;
  auto counting = [&](const Bytes32& d) -> Result<std::vector<Signature>> {
    ++calls;
    return std::vector<Signature>{sign_digest(oracle, d)};
  };
  // The retry signs the digest that was reserved (same timestamp), not a second checkpoint of size 1.
  const auto c = reg->make_checkpoint(kTge + 900, counting).value();
  EXPECT_EQ(c.checkpoint.timestamp, kTge + 500);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(recover_signer(c.digest, c.signatures.at(0)).value(), oracle.address());
}

TEST_F(LogTest, CheckpointsOncePerSize) {
  accept(0);
  accept(1);
  int calls = 0;
  auto counting = [&](const Bytes32& d) -> Result<std::vector<Signature>> {
    ++calls;
    return std::vector<Signature>{sign_digest(oracle, d)};
  };
  const auto c1 = reg->make_checkpoint(kTge + 2000, counting).value();
  EXPECT_EQ(c1.checkpoint.tree_size, 2u);
  EXPECT_EQ(c1.checkpoint.root_hash, reg->log_root().value());
  EXPECT_EQ(c1.digest, eip712::digest(c1.checkpoint, cfg.domain));
  EXPECT_EQ(recover_signer(c1.digest, c1.signatures.at(0)).value(), oracle.address());
  // Same size later: the stored checkpoint, unsigned again.
  const auto c2 = reg->make_checkpoint(kTge + 9000, counting).value();
  EXPECT_EQ(c2.checkpoint.timestamp, c1.checkpoint.timestamp);
  EXPECT_EQ(calls, 1);
  accept(2);
  const auto c3 = reg->make_checkpoint(kTge + 9000, counting).value();
  EXPECT_EQ(c3.checkpoint.tree_size, 3u);
  EXPECT_EQ(reg->checkpoints().value().size(), 2u);
  EXPECT_EQ(reg->latest_checkpoint().value()->checkpoint.tree_size, 3u);
  // Pages, oldest first, with the total; bounds past the end (even 2^64 − 1) give an empty page.
  const auto first = reg->checkpoints(0, 1).value();
  EXPECT_EQ(first.total, 2u);
  ASSERT_EQ(first.checkpoints.size(), 1u);
  EXPECT_EQ(first.checkpoints[0].checkpoint.tree_size, 2u);
  const auto rest = reg->checkpoints(1, 5).value();
  ASSERT_EQ(rest.checkpoints.size(), 1u);
  EXPECT_EQ(rest.checkpoints[0].checkpoint.tree_size, 3u);
  EXPECT_EQ(rest.checkpoints[0].digest, c3.digest);
  EXPECT_EQ(reg->checkpoints(0, std::numeric_limits<std::uint64_t>::max()).value().checkpoints.size(), 2u);
  EXPECT_TRUE(reg->checkpoints(2, 1).value().checkpoints.empty());
  EXPECT_TRUE(reg->checkpoints(std::numeric_limits<std::uint64_t>::max(), std::numeric_limits<std::uint64_t>::max()).value().checkpoints.empty());
  EXPECT_EQ(reg->checkpoints(std::numeric_limits<std::uint64_t>::max(), 1).value().total, 2u);
  // A failing signer leaves no checkpoint behind.
  accept(3);
  auto failing = [](const Bytes32&) -> Result<std::vector<Signature>> { return make_error("keystore_locked", "no key"); };
  EXPECT_EQ(reg->make_checkpoint(kTge + 9500, failing).error().code, "keystore_locked");
  EXPECT_FALSE(reg->checkpoint_at(4).value().has_value());
  reg.reset();
  const auto report = check_integrity(db_in(dir, "r.db")).value();
  EXPECT_TRUE(report.ok()) << report.failures.front();
}

// Review defect: the checkpoint verifier took the domain out of the document, so a LogCheckpoint the same oracle
// key signed for another deployment (another chainId, verifyingContract, name or version) became a trusted root.
TEST_F(LogTest, CheckpointDocumentIsTrustedOnlyUnderTheLogsDomain) {
  accept(0);
  const auto cp = reg->make_checkpoint(kTge + 2000, signer()).value().checkpoint;
  auto document = [&](const eip712::Domain& d) {
    return nlohmann::json{{"typedData", eip712::to_typed_data(cp, d)},
                          {"signature", sign_digest(oracle, eip712::digest(cp, d)).hex()}}
        .dump();
  };
  const OracleSet one{{oracle.address()}, 1};
  std::vector<std::pair<eip712::Domain, std::string>> others(4, {cfg.domain, ""});
  others[0].first.chain_id = 31337;
  others[0].second = "typedData.domain.chainId";
  others[1].first.verifying_contract = Address::parse("0x000000000000000000000000000000000000dEaD").value();
  others[1].second = "typedData.domain.verifyingContract";
  others[2].first.name = "Some Testnet Deployment";
  others[2].second = "typedData.domain.name";
  others[3].first.version = "9";
  others[3].second = "typedData.domain.version";
  for (const auto& [domain, field] : others) {
    const std::string text = document(domain);
    for (const auto& r : {verify_checkpoint_document(text, oracle.address(), cfg.domain),
                          verify_checkpoint_document(text, one, cfg.domain)}) {
      ASSERT_FALSE(r.ok()) << field;
      EXPECT_EQ(r.error().code, "domain_mismatch") << field;
      EXPECT_EQ(r.error().field, field);
    }
  }
  const auto good = verify_checkpoint_document(document(cfg.domain), oracle.address(), cfg.domain);
  ASSERT_TRUE(good.ok()) << good.error().code;
  EXPECT_EQ(good->tree_size, 1u);
  EXPECT_EQ(good->root, cp.root_hash);
  EXPECT_TRUE(verify_checkpoint_document(document(cfg.domain), one, cfg.domain).ok());
}

TEST_F(LogTest, RejectionLeavesOnlyItsRecord) {
  RejectRequest r;
  r.episode_hash = keccak256(std::string_view("bad"));
  r.contributor = contributor;
  r.validator_id = keccak256(std::string_view("validator"));
  r.band = 0;
  r.reasons = {"fell"};
  r.recorded_at = kTge + 10;
  ASSERT_TRUE(reg->record_rejection(r).ok());
  ASSERT_TRUE(reg->record_rejection(r).ok());  // idempotent: one record per (episodeHash, validatorId)
  r.validator_id = keccak256(std::string_view("validator 2"));
  ASSERT_TRUE(reg->record_rejection(r).ok());
  EXPECT_EQ(reg->log_size().value(), 0u);
  EXPECT_FALSE(reg->find_attestation(r.episode_hash).value().has_value());
  r.reasons.clear();
  EXPECT_EQ(reg->record_rejection(r).error().code, "missing_reasons");
  auto bad = make_request(9, oracle, cfg.domain, contributor, kTge + 1000);
  bad.attestation.band = 0;
  EXPECT_EQ(reg->accept_episode(bad).error().code, "invalid_band");
  auto late = make_request(10, oracle, cfg.domain, contributor, ~std::uint64_t{0});
  EXPECT_EQ(reg->accept_episode(late).error().code, "invalid_timestamp");
}

// Review defect: a NaN quality, weight factor or novelty failed accept_episode with db_constraint on SQLite (NaN
// binds as NULL into REAL NOT NULL) after the oracle signed, while PostgreSQL stored NaN. Both now refuse it first.
TEST_F(LogTest, NonFiniteScoresAreRefusedBeforeAnythingIsWritten) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(AcceptRequest&)> spoil;
    std::string code, field;
  };
  const std::vector<Case> cases = {
      {[&](AcceptRequest& r) { r.quality = nan; }, "invalid_quality", "quality"},
      {[&](AcceptRequest& r) { r.quality = -inf; }, "invalid_quality", "quality"},
      {[&](AcceptRequest& r) { r.novelty = nan; }, "invalid_novelty", "novelty"},
      {[&](AcceptRequest& r) { r.weight.task_weight = nan; }, "invalid_weight_factor", "weight.task_weight"},
      {[&](AcceptRequest& r) { r.weight.diversity_multiplier = inf; }, "invalid_weight_factor",
       "weight.diversity_multiplier"},
      {[&](AcceptRequest& r) { r.weight.band_multiplier = nan; }, "invalid_weight_factor", "weight.band_multiplier"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    AcceptRequest r = make_request(i, oracle, cfg.domain, contributor, kTge + 1000);
    cases[i].spoil(r);
    const auto out = reserve_and_accept(*reg, r);
    ASSERT_FALSE(out.ok()) << cases[i].field;
    EXPECT_EQ(out.error().code, cases[i].code) << cases[i].field;
    EXPECT_EQ(out.error().field, cases[i].field);
    EXPECT_FALSE(reg->find_attestation(r.attestation.episode_hash).value().has_value());
  }
  EXPECT_EQ(reg->log_size().value(), 0u);
  RejectRequest rej;
  rej.episode_hash = keccak256(std::string_view("bad"));
  rej.contributor = contributor;
  rej.validator_id = keccak256(std::string_view("validator"));
  rej.reasons = {"fell"};
  rej.recorded_at = kTge + 10;
  rej.quality = nan;
  EXPECT_EQ(reg->record_rejection(rej).error().code, "invalid_quality");
  rej.quality = 0.5;
  rej.novelty = inf;
  EXPECT_EQ(reg->record_rejection(rej).error().code, "invalid_novelty");
  rej.novelty = 0.25;
  EXPECT_TRUE(reg->record_rejection(rej).ok());
  EXPECT_EQ(accept(100).stored.log_index, 0u);  // a finite request after the refusals is the first leaf
}

TEST_F(LogTest, DomainIsPinned) {
  reg.reset();
  RegistryConfig other = cfg;
  other.domain.chain_id = 1;
  EXPECT_EQ(Registry::open(db_in(dir, "r.db"), other).error().code, "domain_mismatch");
  EXPECT_TRUE(Registry::open(db_in(dir, "r.db"), cfg).ok());
  auto ro = Registry::open_read_only(db_in(dir, "r.db")).value();
  EXPECT_EQ(ro->config().domain.chain_id, cfg.domain.chain_id);
  EXPECT_EQ(ro->log_size().value(), 0u);
}

// Instances sharing a database must sign with one key: the first one pins it, another is refused.
TEST_F(LogTest, OracleSignersArePinned) {
  const Address a = key_from_seed("oracle a").address(), b = key_from_seed("oracle b").address();
  ASSERT_TRUE(reg->pin_oracle_signers({a}).ok());
  EXPECT_TRUE(reg->pin_oracle_signers({a}).ok());
  auto second = Registry::open(db_in(dir, "r.db"), cfg).value();  // another instance on the same database
  const auto refused = second->pin_oracle_signers({b});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, "oracle_key_mismatch");
  EXPECT_EQ(refused.error().field, "oracle.signers");
  EXPECT_EQ(second->pin_oracle_signers({a, b}).error().code, "oracle_key_mismatch");
  EXPECT_TRUE(second->pin_oracle_signers({a}).ok());
}

TEST_F(LogTest, LedgerConfigIsPinned) {
  reg.reset();
  const auto refused = [&](auto change) {
    RegistryConfig other = cfg;
    change(other.ledger);
    auto r = Registry::open(db_in(dir, "r.db"), other);
    return r.ok() ? std::string("opened") : r.error().code + " " + r.error().field;
  };
  EXPECT_EQ(refused([](LedgerConfig& l) { l.credit_price_wei = 7; }), "ledger_config_mismatch ledger.credit_price_wei");
  EXPECT_EQ(refused([](LedgerConfig& l) { l.tge_time += 1; }), "ledger_config_mismatch ledger.tge_time");
  EXPECT_EQ(refused([](LedgerConfig& l) { l.base_capacity += 1; }), "ledger_config_mismatch ledger.base_capacity");
  EXPECT_EQ(refused([](LedgerConfig& l) { std::swap(l.routing_bps[0], l.routing_bps[1]); }),
            "ledger_config_mismatch ledger.routing_bps");
  EXPECT_EQ(refused([](LedgerConfig&) {}), "opened");
  auto ro = Registry::open_read_only(db_in(dir, "r.db")).value();
  EXPECT_EQ(ro->config().ledger.credit_price_wei, cfg.ledger.credit_price_wei);
  EXPECT_EQ(ro->config().ledger.tge_time, cfg.ledger.tge_time);
  EXPECT_EQ(ro->config().ledger.routing_bps, cfg.ledger.routing_bps);
}

TEST(Migrations, RefusesNewerSchema) {
  TempDir dir;
  { ASSERT_TRUE(Registry::open(db_in(dir, "r.db"), test_config()).ok()); }
  set_schema_version_raw(db_in(dir, "r.db"), 99);
  EXPECT_EQ(Registry::open(db_in(dir, "r.db"), test_config()).error().code, "schema_too_new");
}
