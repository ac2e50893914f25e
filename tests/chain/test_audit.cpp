// The auditor (`hanctl audit`, han::chain::audit) on a registry anchored to its own ProofRegistry: it
// reconciles, then names each tampering precisely: an attestation field altered, a leaf deleted, a
// checkpoint signed over a forked tree, an on-chain anchor that differs, a signature from outside the
// oracle set; and the --state file catches a log rewritten below the last verified checkpoint.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "chain_suite.h"
#include "han/chain/audit.h"

namespace han::test {
namespace {

using registry::PublicationStatus;
using registry::testing::TempDir;

struct Audited {
  TempDir dir;
  Address proof_registry;
  std::uint64_t size = 8;
};
Audited* base = nullptr;

class Audit : public ChainE2E {
 protected:
  void SetUp() override {
    ChainE2E::SetUp();
    if (base) return;
    base = new Audited;
    base->proof_registry = deploy_proof_registry();
    auto reg = registry_with(base->dir, 8, 40, base->proof_registry);
    auto cp = reg->make_checkpoint(now(), quorum_signer({0, 2})).value();
    chain::PublisherConfig pc;
    pc.confirmations = 1;
    auto pub = chain::Publisher::create(*reg, *g->rpc, g->publisher, pc).value();
    ASSERT_EQ(pub.publish(cp, now()).value(), PublicationStatus::confirmed);
  }
  static void TearDownTestSuite() {
    delete base;
    base = nullptr;
  }

  /// A copy of the audited database to tamper with.
  std::string copy(const TempDir& dir) {
    const std::string to = dir.file("copy.db");
    std::filesystem::copy_file(base->dir.file("reg.db"), to);
    return to;
  }

  static void exec(const std::string& db, const std::string& sql) {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(raw, ("PRAGMA foreign_keys = OFF; " + sql).c_str(), nullptr, nullptr, &err), SQLITE_OK)
        << (err ? err : "");
    sqlite3_free(err);
    sqlite3_close(raw);
  }

  static void exec_blob(const std::string& db, const std::string& sql, const Bytes& blob) {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(raw, sql.c_str(), -1, &st, nullptr), SQLITE_OK);
    sqlite3_bind_blob(st, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_finalize(st);
    sqlite3_close(raw);
  }

  chain::AuditReport run(const std::string& db, std::optional<chain::TrustedCheckpoint> state = std::nullopt) {
    chain::AuditOptions o;
    o.db_path = db;
    o.rpc = &*g->rpc;
    o.proof_registry = base->proof_registry;
    o.last_verified = state;
    auto r = chain::audit(o);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().detail);
    return r.ok() ? *r : chain::AuditReport{};
  }

  static bool has(const chain::AuditReport& r, const std::string& kind, const std::string& where) {
    for (const auto& f : r.findings)
      if (f.kind == kind && f.where.find(where) != std::string::npos) return true;
    return false;
  }

  static std::string listing(const chain::AuditReport& r) {
    std::string s;
    for (const auto& f : r.findings) s += f.kind + " at " + f.where + ": " + f.detail + "\n";
    return s;
  }

  static Bytes sig_blob(const std::vector<Signature>& sigs) {
    Bytes out;
    for (const auto& s : sigs) append(out, s.bytes);
    return out;
  }

  std::vector<std::string> cli(const std::string& db, const std::string& state) {
    return {HAN_HANCTL, "audit", "--db", db, "--rpc", g->node.url(), "--registry", to_hex(base->proof_registry.bytes),
            "--state", state, "--json"};
  }
};

TEST_F(Audit, ReconcilesAndKeepsState) {
  const auto r = run(base->dir.file("reg.db"));
  EXPECT_TRUE(r.ok()) << listing(r);
  EXPECT_EQ(r.entries, 8u);
  EXPECT_EQ(r.checkpoints, 1u);
  EXPECT_EQ(r.anchors, 1u);
  ASSERT_TRUE(r.newest_verified);
  EXPECT_EQ(r.newest_verified->tree_size, 8u);

  TempDir dir;
  const std::string state = dir.file("state.json");
  EXPECT_EQ(wait_exit(spawn(cli(base->dir.file("reg.db"), state), dir.file("out.txt"))), 0) << slurp(dir.file("out.txt"));
  const auto doc = nlohmann::json::parse(slurp(state));
  EXPECT_EQ(doc["tree_size"], 8);
  EXPECT_NE(slurp(dir.file("out.txt")).find("\"ok\": true"), std::string::npos);
}

TEST_F(Audit, AlteredAttestationField) {
  TempDir dir;
  const auto db = copy(dir);
  exec(db, "UPDATE attestations SET mpjpe_um = mpjpe_um + 1 WHERE log_index = 2");
  const auto r = run(db);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has(r, "integrity", "database")) << listing(r);
  EXPECT_TRUE(has(r, "quorum_not_met", "entry 2 ")) << listing(r);  // the signatures no longer cover it
  EXPECT_FALSE(has(r, "quorum_not_met", "entry 3 ")) << listing(r);
  // And through the CLI: exit 1, the drift named.
  EXPECT_EQ(wait_exit(spawn(cli(db, dir.file("state.json")), dir.file("out.txt"))), 1);
  EXPECT_NE(slurp(dir.file("out.txt")).find("entry 2 "), std::string::npos) << slurp(dir.file("out.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("state.json"))) << "no state is written for a failed audit";
}

TEST_F(Audit, DeletedLeaf) {
  TempDir dir;
  const auto db = copy(dir);
  exec(db, "DELETE FROM log_leaves WHERE idx = 7; DELETE FROM log_nodes WHERE level = 0 AND idx = 7");
  const auto trusted = run(base->dir.file("reg.db")).newest_verified.value();
  const auto r = run(db, trusted);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has(r, "integrity", "database")) << listing(r);
}

TEST_F(Audit, LeafWithoutItsAttestation) {
  TempDir dir;
  const auto db = copy(dir);
  exec(db, "DELETE FROM attestations WHERE log_index = 5");
  const auto r = run(db);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has(r, "attestation_missing", "entry 5")) << listing(r);
  EXPECT_FALSE(has(r, "attestation_missing", "entry 4")) << listing(r);
}

TEST_F(Audit, CheckpointOverAForkedTree) {
  TempDir dir;
  const auto db = copy(dir);
  auto reg = registry::Registry::open_read_only(db).value();
  auto cp = reg->checkpoint_at(8).value().value();
  reg.reset();
  cp.checkpoint.root_hash = keccak256(std::string_view("forked tree"));
  const Bytes32 d = eip712::digest(cp.checkpoint, config(base->proof_registry).domain);
  exec_blob(db, "UPDATE checkpoints SET root_hash = x'" + cp.checkpoint.root_hash.hex().substr(2) + "', digest = x'" +
                    d.hex().substr(2) + "', signatures = ?1 WHERE tree_size = 8",
            sig_blob({sign_digest(g->oracles[0], d), sign_digest(g->oracles[1], d)}));
  const auto r = run(db);
  EXPECT_TRUE(has(r, "fork", "checkpoint 8")) << listing(r);
  EXPECT_TRUE(has(r, "anchor_mismatch", "anchor 8")) << listing(r);
  EXPECT_FALSE(has(r, "quorum_not_met", "checkpoint 8")) << "properly signed: the fork is the finding";
}

TEST_F(Audit, SignatureOutsideTheOracleSet) {
  TempDir dir;
  const auto db = copy(dir);
  auto reg = registry::Registry::open_read_only(db).value();
  const auto stored = reg->attestation_at(3).value().value();
  reg.reset();
  exec_blob(db, "UPDATE attestations SET signatures = ?1 WHERE log_index = 3",
            sig_blob({sign_digest(g->oracles[0], stored.digest), sign_digest(g->outsider, stored.digest)}));
  const auto r = run(db);
  EXPECT_TRUE(has(r, "signer_not_oracle", "entry 3 ")) << listing(r);
  EXPECT_TRUE(has(r, "quorum_not_met", "entry 3 ")) << listing(r);
  EXPECT_NE(listing(r).find(g->outsider.address().checksummed()), std::string::npos);
}

TEST_F(Audit, StateCatchesARewrittenLog) {
  // Another log of the same size, internally consistent, audited against the state of the first.
  TempDir dir;
  auto other = registry_with(dir, 8, 41, base->proof_registry);
  const auto trusted = run(base->dir.file("reg.db")).newest_verified.value();
  other.reset();
  const auto r = run(dir.file("reg.db"), trusted);
  EXPECT_TRUE(has(r, "fork", "state 8")) << listing(r);
}

// Last: it anchors a second root on the audited ProofRegistry.
TEST_F(Audit, ZDifferingOnChainAnchor) {
  TempDir dir;
  const auto db = copy(dir);
  {
    auto reg = registry::Registry::open(db, config(base->proof_registry)).value();
    auto req = registry::testing::make_request(4099, g->oracles[0], config(base->proof_registry).domain,
                                               PrivateKey::generate().address(), registry::testing::kTge + 10);
    req.signatures.push_back(sign_digest(g->oracles[2], eip712::digest(req.attestation, config(base->proof_registry).domain)));
    ASSERT_TRUE(registry::testing::reserve_and_accept(*reg, req).ok());
    ASSERT_TRUE(reg->make_checkpoint(now(), quorum_signer({0, 1})).ok());
  }
  EXPECT_TRUE(run(db).ok()) << "before the foreign anchor: " << listing(run(db));
  TempDir fork_dir;
  auto fork = registry_with(fork_dir, 9, 42, base->proof_registry);
  auto cp = fork->make_checkpoint(now(), quorum_signer({1, 2})).value();
  chain::PublisherConfig pc;
  pc.confirmations = 1;
  auto pub = chain::Publisher::create(*fork, *g->rpc, g->publisher, pc).value();
  ASSERT_EQ(pub.publish(cp, now()).value(), PublicationStatus::confirmed);
  const auto r = run(db);
  EXPECT_TRUE(has(r, "anchor_mismatch", "anchor 9")) << listing(r);
}

}  // namespace
}  // namespace han::test
