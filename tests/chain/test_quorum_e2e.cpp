// Issue 8 must-show: three gateway processes on a real local EVM (hardhat), m = 2 of 3. The leader
// (`hanctl serve`) and two co-signers (`hanctl serve --cosigner`, each with its own key, gate and signing
// record) attest episodes submitted over HTTP; the served signatures pass the library, `hanctl verify`
// and ProofRegistry.verifyAttestation; a co-signed checkpoint is published and stored on-chain; a veHAN
// lock made on-chain reaches GET /v1/vehan/{address}. One co-signer down still gives 2-of-3; a co-signer
// with another assist budget refuses, naming the validatorId; with only it left, nothing is recorded (503).
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <filesystem>
#include <functional>

#include "chain_suite.h"
#include "gateway_node.h"
#include "han/chain/indexer.h"
#include "han/eip712/hash.h"
#include "han/chain/proof_registry.h"
#include "han/registry/quorum.h"
#include "han/validator/motion_io.h"
#include "http_client.h"

namespace han::test {
namespace {

using nlohmann::json;

struct Cluster {
  std::unique_ptr<GatewayNode> leader, c1, c2;
  std::string leader_ingest, leader_admin;
  std::string c2_key;  // the leader's ingest key at co-signer 2 (the test asks it directly too)
  eip712::Domain domain;
  PrivateKey contributor = PrivateKey::generate(), device = PrivateKey::generate();
  std::string alt_gate;  // gate.json with another assist budget
  json binding;          // the device's binding as POST /v1/devices took it (the leader forwards it)
};
Cluster* k = nullptr;

class Quorum : public ChainE2E {
 protected:
  static void SetUpTestSuite() {
    ChainE2E::SetUpTestSuite();
    if (k || !g || !g->rpc) return;
    k = new Cluster;
    k->domain = {"Humanoid Network Oracle", "1", kChainId, g->proof_registry};
    const std::map<std::string, std::string> common = {
        {"HAN_DOMAIN_CHAIN_ID", std::to_string(kChainId)},
        {"HAN_DOMAIN_VERIFYING_CONTRACT", g->proof_registry.checksummed()},
        {"HAN_SERVER_VALIDATOR_WORKERS", "1"},
        {"HAN_SERVER_CHECKPOINT_INTERVAL_S", "86400"},  // checkpoints on demand only, so the test decides
    };
    k->leader = std::make_unique<GatewayNode>(g->oracles[0], false);
    k->c1 = std::make_unique<GatewayNode>(g->oracles[1], true);
    k->c2 = std::make_unique<GatewayNode>(g->oracles[2], true);
    std::string cosigners = "[";
    for (auto* c : {k->c1.get(), k->c2.get()}) {
      c->env = common;
      const std::string key = c->api_key("ingest");
      write_private(c->file("leader.key"), key);
      if (c == k->c2.get()) k->c2_key = key;
      c->start();
      cosigners += std::string(cosigners.size() > 1 ? ", " : "") + "{url = \"" + c->url() + "\", key_file = \"" +
                   c->file("leader.key") + "\"}";
    }
    std::string oracles = "[";
    for (int i = 0; i < 3; ++i) oracles += std::string(i ? ", " : "") + "\"" + g->oracles[i].address().checksummed() + "\"";
    k->leader->env = common;
    k->leader->env["HAN_QUORUM_M"] = "2";
    k->leader->env["HAN_QUORUM_TIMEOUT_MS"] = "120000";  // a loaded test machine runs three gates at once
    k->leader->env["HAN_QUORUM_ORACLES"] = oracles + "]";
    k->leader->env["HAN_QUORUM_COSIGNERS"] = cosigners + "]";
    k->leader_ingest = k->leader->api_key("ingest");
    k->leader_admin = k->leader->api_key("admin");
    k->leader->start();

    // Co-signer 2's later config: the same gate but another assist budget (so another validatorId).
    std::ifstream in(std::string(HAN_SOURCE_DIR) + "/config/gate.json");
    json gate = json::parse(in);
    gate["tracker"]["assist_budget"] = 0.4;
    k->alt_gate = k->c2->file("gate_alt.json");
    std::ofstream(k->alt_gate) << gate.dump(2);
  }
  static void TearDownTestSuite() {
    delete k;
    k = nullptr;
  }
  void SetUp() override {
    ChainE2E::SetUp();
    ASSERT_TRUE(k) << "no cluster";
  }

  /// A signed POST /v1/episodes body: the first `frames` frames of the bundled walk.
  static json episode(std::size_t frames) {
    return signed_episode(frames, k->device, k->contributor.address(), k->domain);
  }

  static std::vector<Signature> signatures_of(const json& served) {
    std::vector<Signature> out;
    for (const auto& s : served["signatures"]) out.push_back(Signature::from_hex(s.get<std::string>()).value());
    return out;
  }

  static registry::OracleSet oracle_set() {
    return {{g->oracles[0].address(), g->oracles[1].address(), g->oracles[2].address()}, 2};
  }

  /// Submits and checks a 201 whose signatures are exactly `signers` (in the oracle set, distinct).
  static json accepted(std::size_t frames, std::vector<int> signers) {
    const auto r = call(*k->leader, "POST", "/v1/episodes", episode(frames), k->leader_ingest);
    EXPECT_EQ(r.status, 201) << r.body;
    const json body = r.json();
    if (r.status != 201) return body;
    const auto att = eip712::motion_attestation_from_typed_data(body["typedData"], k->domain).value();
    const auto q = registry::check_quorum(eip712::digest(att, k->domain), signatures_of(body), oracle_set());
    EXPECT_TRUE(q.met());
    std::vector<Address> want;
    for (int i : signers) want.push_back(g->oracles[i].address());
    EXPECT_EQ(q.signers, want);
    return body;
  }
};

TEST_F(Quorum, ThreeNodesSignEveryAttestationAndEachVerifierAcceptsIt) {
  k->binding = device_binding(k->device, k->contributor, k->domain);
  const auto bound = call(*k->leader, "POST", "/v1/devices", k->binding, k->leader_ingest);
  ASSERT_EQ(bound.status, 201) << bound.body;
  const json served = accepted(60, {0, 1, 2});
  ASSERT_TRUE(served.contains("typedData"));
  const auto att = eip712::motion_attestation_from_typed_data(served["typedData"], k->domain).value();
  EXPECT_TRUE(chain::verify_attestation_onchain(*g->rpc, g->proof_registry, att, signatures_of(served)).value());
  EXPECT_FALSE(chain::verify_attestation_onchain(*g->rpc, g->proof_registry, att, {signatures_of(served)[0]}).value())
      << "one signer is below the contract's quorum";

  // hanctl verify with the oracle set: the served document passes with m = 2, not with m = 3 minus one.
  const std::string file = k->leader->file("att.json");
  std::ofstream(file) << served.dump();
  std::string oracles;
  for (int i = 0; i < 3; ++i) oracles += (i ? "," : "") + g->oracles[i].address().checksummed();
  auto [ok, out] = run_env({HAN_HANCTL, "verify", file, "--oracles", oracles, "--quorum", "2"}, {}, k->leader->file("v.txt"));
  EXPECT_EQ(ok, 0) << out;
  json one = served;
  one["signatures"] = json::array({served["signatures"][0]});
  std::ofstream(file, std::ios::trunc) << one.dump();
  auto [bad, out2] = run_env({HAN_HANCTL, "verify", file, "--oracles", oracles, "--quorum", "2"}, {}, k->leader->file("v.txt"));
  EXPECT_EQ(bad, 1) << out2;
  EXPECT_NE(out2.find("quorum_not_met"), std::string::npos) << out2;
}

TEST_F(Quorum, OneCosignerDownStillGivesTwoOfThree) {
  EXPECT_EQ(k->c2->stop(SIGKILL), 128 + SIGKILL);
  accepted(61, {0, 1});
}

TEST_F(Quorum, CosignerWithAnotherBudgetRefusesNamingTheValidatorId) {
  k->c2->env["HAN_GATE_CONFIG"] = k->alt_gate;
  k->c2->start();
  const json request = episode(62);
  const auto r = call(*k->leader, "POST", "/v1/episodes", request, k->leader_ingest);
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(signatures_of(r.json()).size(), 2u) << "co-signer 2 must not have signed";
  // The leader's proposal, sent to co-signer 2 directly: refused, the validatorId named with both values.
  const json proposal = {{"episode", request}, {"deviceBinding", k->binding}, {"attestation", r.json()["typedData"]},
                         {"digest", r.json()["digest"]}, {"novelty", nullptr}};
  const auto refused = call(*k->c2, "POST", "/v1/cosign/attestation", proposal, k->c2_key);
  EXPECT_EQ(refused.status, 409) << refused.body;
  const json body = refused.json();
  EXPECT_EQ(body["error"], "attestation_differs");
  EXPECT_EQ(body["field"], "validatorId") << body.dump();
  bool named = false;
  for (const auto& d : body["differences"])
    named |= d["field"] == "validatorId" && d["leader"] == r.json()["typedData"]["message"]["validatorId"] &&
             d["cosigner"] == body["validatorId"] && d["cosigner"] != d["leader"];
  EXPECT_TRUE(named) << body.dump();
  // Without a key, or with a tampered digest, nothing is signed either.
  EXPECT_EQ(call(*k->c2, "POST", "/v1/cosign/attestation", proposal).status, 401);
  json forged = proposal;
  forged["digest"] = "0x" + std::string(64, '1');
  EXPECT_EQ(call(*k->c2, "POST", "/v1/cosign/attestation", forged, k->c2_key).status, 400);
}

TEST_F(Quorum, FewerThanMRecordsNothingAndAnswers503) {
  EXPECT_EQ(k->c1->stop(), 0);
  const json request = episode(63);
  const auto size_before = call(*k->leader, "GET", "/v1/log/entries?start=0&count=1").json()["treeSize"];
  const auto r = call(*k->leader, "POST", "/v1/episodes", request, k->leader_ingest);
  EXPECT_EQ(r.status, 503) << r.body;
  EXPECT_EQ(r.json()["error"], "quorum_not_met");
  EXPECT_NE(r.json()["detail"].get<std::string>().find("validatorId"), std::string::npos) << r.body;
  EXPECT_EQ(call(*k->leader, "GET", "/v1/log/entries?start=0&count=1").json()["treeSize"], size_before);
  const auto hash = validator::episode_hash(validator::parse_motion_csv(walk_frames(63), 30, {}).value()).hex();
  EXPECT_EQ(call(*k->leader, "GET", "/v1/attestations/" + hash).status, 404) << "nothing recorded";
  // Co-signer 1 back: the same episode now goes through, 2 of 3.
  k->c1->start();
  const auto again = call(*k->leader, "POST", "/v1/episodes", request, k->leader_ingest);
  EXPECT_EQ(again.status, 201) << again.body;
}

TEST_F(Quorum, CheckpointIsCosignedPublishedAndStoredOnChain) {
  const auto made = call(*k->leader, "POST", "/v1/log/checkpoint", nullptr, k->leader_admin);
  ASSERT_EQ(made.status, 200) << made.body;
  const json cp = made.json();
  const auto checkpoint = eip712::log_checkpoint_from_typed_data(cp["typedData"], k->domain).value();
  EXPECT_EQ(checkpoint.tree_size, 4u);
  // Every co-signer recomputed the root from the entries it was sent (co-signer 2 missed two episodes but
  // not the log): all three sign.
  const auto q = registry::check_quorum(eip712::digest(checkpoint, k->domain), signatures_of(cp), oracle_set());
  EXPECT_EQ(q.signers.size(), 3u) << cp.dump();

  // hanctl log verify --checkpoint with the oracle set (the served signatures[]) against an inclusion proof.
  const std::string cp_file = k->leader->file("cp.json"), proof_file = k->leader->file("proof.json");
  std::ofstream(cp_file) << cp.dump();
  std::ofstream(proof_file) << call(*k->leader, "GET", "/v1/log/proof/inclusion?index=2&size=4").body;
  std::string oracles;
  for (int i = 0; i < 3; ++i) oracles += (i ? "," : "") + g->oracles[i].address().checksummed();
  auto [code, out] = run_env({HAN_HANCTL, "log", "verify", "--proof", proof_file, "--checkpoint", cp_file, "--oracles",
                              oracles, "--quorum", "2", "--chain-id", to_decimal(k->domain.chain_id), "--contract",
                              k->domain.verifying_contract.checksummed()},
                             {}, k->leader->file("lv.txt"));
  EXPECT_EQ(code, 0) << out;

  // Anchored by `hanctl chain publish` (the server's co-signed checkpoint, no oracle key given).
  const std::string ks = k->leader->file("publisher.json"), pw = k->leader->file("publisher.pw");
  write_private(ks, eip712::encrypt_keystore(g->publisher, "pub-pw", {1024, 8, 1}).dump());
  write_private(pw, "pub-pw");
  auto [pub, pout] = run_env({HAN_HANCTL, "chain", "publish", "--db", k->leader->db(), "--rpc", g->node.url(),
                              "--keystore", ks, "--password-file", pw, "--confirmations", "1", "--timeout", "60"},
                             {}, k->leader->file("pub.txt"));
  ASSERT_EQ(pub, 0) << pout;
  EXPECT_EQ(anchors_at(4), 1u);
  EXPECT_EQ(chain::anchored_root(*g->rpc, g->proof_registry, 4).value(), checkpoint.root_hash);
}

TEST_F(Quorum, VeHanLockOnChainReachesTheGateway) {
  auto& rpc = *g->rpc;
  PrivateKey user = PrivateKey::generate();
  fund(rpc, user.address());
  const uint256 amount("7000000000000000000");
  transact_sig(rpc, g->deployer, g->token, "mint(address,uint256)", {addr_v(user.address()), uint_v(amount)});
  transact_sig(rpc, user, g->token, "approve(address,uint256)", {addr_v(g->vault), uint_v(amount)});
  const std::uint64_t unlock = block_time(rpc) + 20 * registry::kWeek;
  transact(rpc, user, g->vault, "VeHanVault", "createLock", {uint_v(amount), uint_v(unlock)});
  auto [code, out] = run_env({HAN_HANCTL, "chain", "index", "--db", k->leader->db(), "--rpc", g->node.url(), "--vault",
                              g->vault.checksummed(), "--confirmations", "1"},
                             {}, k->leader->file("index.txt"));
  ASSERT_EQ(code, 0) << out;
  const auto r = call(*k->leader, "GET", "/v1/vehan/" + user.address().checksummed(), nullptr, k->leader_ingest);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.json()["amount"], "7000000000000000000") << r.body;
  EXPECT_EQ(r.json()["unlockTime"], unlock / registry::kWeek * registry::kWeek);
}

}  // namespace
}  // namespace han::test

namespace han::test {
namespace {

void exec_sql(const std::string& db, const std::string& sql, const Bytes& blob = {}) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA foreign_keys = OFF", nullptr, nullptr, nullptr), SQLITE_OK);
  for (const char* rest = sql.c_str(); *rest;) {
    ASSERT_EQ(sqlite3_prepare_v2(raw, rest, -1, &st, &rest), SQLITE_OK) << sqlite3_errmsg(raw);
    if (!st) break;
    if (!blob.empty() && sqlite3_bind_parameter_count(st) > 0)
      sqlite3_bind_blob(st, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE) << sqlite3_errmsg(raw);
    sqlite3_finalize(st);
  }
  sqlite3_close(raw);
}

Bytes sig_blob(const std::vector<Signature>& sigs) {
  Bytes out;
  for (const auto& s : sigs) append(out, s.bytes);
  return out;
}

std::vector<std::string> audit_cli(const std::string& url, const std::string& state) {
    return {HAN_HANCTL, "audit", "--gateway", url, "--rpc", g->node.url(), "--registry",
            g->proof_registry.checksummed(), "--state", state, "--json"};
  }

/// A plain gateway serving a tampered copy of the (stopped) leader's database, audited over HTTP.
std::pair<int, std::string> audit_tampered(const std::function<void(const std::string& db)>& tamper,
                                                    const std::string& state) {
    GatewayNode copy(g->oracles[0], false);
    std::filesystem::copy_file(k->leader->db(), copy.db(), std::filesystem::copy_options::overwrite_existing);
    tamper(copy.db());
    copy.env = k->leader->env;
    copy.env.erase("HAN_QUORUM_M");
    copy.env.erase("HAN_QUORUM_ORACLES");
    copy.env.erase("HAN_QUORUM_COSIGNERS");
    copy.start();
    auto out = run_env(audit_cli(copy.url(), state), {}, copy.file("audit.txt"));
    EXPECT_EQ(copy.stop(), 0);
    return out;
}

// Last: it stops the leader and serves tampered copies of its database.
TEST_F(Quorum, ZAuditOverHttpPassesThenNamesEachTampering) {
  const std::string state = k->leader->file("audit_state.json");
  auto [code, out] = run_env(audit_cli(k->leader->url(), state), {}, k->leader->file("audit.txt"));
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("\"ok\": true"), std::string::npos) << out;
  EXPECT_NE(out.find("\"entries\": 4"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(state));
  EXPECT_EQ(k->leader->stop(), 0);

  const std::string scratch = k->leader->file("scratch_state.json");
  auto expect_drift = [&](const std::string& what, const std::function<void(const std::string&)>& tamper,
                          const std::vector<std::string>& findings) {
    std::filesystem::copy_file(state, scratch, std::filesystem::copy_options::overwrite_existing);
    auto [c, text] = audit_tampered(tamper, scratch);
    EXPECT_EQ(c, 1) << what << ":\n" << text;
    for (const auto& f : findings) EXPECT_NE(text.find(f), std::string::npos) << what << ": no " << f << " in\n" << text;
  };
  expect_drift("an attestation field altered",
               [](const std::string& db) { exec_sql(db, "UPDATE attestations SET quality_bps = quality_bps + 1 WHERE log_index = 1"); },
               {"\"kind\": \"entry_altered\"", "\"where\": \"entry 1 "});
  expect_drift("a leaf served without its attestation",
               [](const std::string& db) { exec_sql(db, "DELETE FROM attestations WHERE log_index = 2"); },
               {"\"kind\": \"attestation_missing\"", "\"where\": \"entry 2\""});
  expect_drift("a leaf deleted",
               [](const std::string& db) {
                 exec_sql(db, "DELETE FROM attestations WHERE log_index = 3; DELETE FROM log_leaves WHERE idx = 3; "
                              "DELETE FROM log_nodes WHERE level = 0 AND idx = 3");
               },
               {"\"kind\": \"log_shrunk\"", "\"where\": \"state 4\""});
  expect_drift("a checkpoint over a forked tree, anchored root differing",
               [](const std::string& db) {
                 eip712::LogCheckpoint forked{4, keccak256(std::string_view("forked tree")), ChainE2E::now()};
                 const Bytes32 d = eip712::digest(forked, k->domain);
                 exec_sql(db, "UPDATE checkpoints SET root_hash = x'" + forked.root_hash.hex().substr(2) + "', timestamp = " +
                                  std::to_string(forked.timestamp) + ", digest = x'" + d.hex().substr(2) +
                                  "', signatures = ?1 WHERE tree_size = 4",
                          sig_blob({sign_digest(g->oracles[0], d), sign_digest(g->oracles[1], d)}));
               },
               {"\"kind\": \"fork\"", "\"where\": \"checkpoint 4\"", "\"kind\": \"anchor_mismatch\""});
  expect_drift("a signature from outside the oracle set",
               [](const std::string& db) {
                 auto reg = registry::Registry::open_read_only(db).value();
                 const auto stored = reg->attestation_at(2).value().value();
                 reg.reset();
                 exec_sql(db, "UPDATE attestations SET signatures = ?1 WHERE log_index = 2",
                          sig_blob({sign_digest(g->oracles[0], stored.digest), sign_digest(g->outsider, stored.digest)}));
               },
               {"\"kind\": \"signer_not_oracle\"", "\"where\": \"entry 2 ", g->outsider.address().checksummed()});
}

}  // namespace
}  // namespace han::test
