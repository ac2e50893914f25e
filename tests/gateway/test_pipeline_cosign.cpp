// A co-signer re-runs SPEC §2 step 3 on the leader's proposal (docs/chain.md "Quorum"): the device's
// submission signature must recover to a device that the contributor-signed binding the leader forwards
// (or the co-signer's own registry) binds to exactly this contributor, within this node's capture window.
// A refusal is 4xx naming the field, and the co-signer records and signs nothing. One leader episode (a
// short clip, one gate run) gives a genuine proposal; only the last case runs the co-signer's gate.
// Then a quorum end to end (a leader pipeline, a co-signer behind the real HTTP server, m = 2): a retry
// after the corpus changed is co-signed as it was reserved.
#include <sys/stat.h>

#include <atomic>

#include "cosign_client.h"
#include "han/gateway/http/serve.h"
#include "han/registry/quorum.h"
#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

struct CosignProvenance : ::testing::Test {
  static PipelineHarness* leader;
  static PipelineHarness* cosigner;
  static json episode;   // the leader's request
  static json accepted;  // the leader's 201 body (typedData, digest)
  static void SetUpTestSuite() {
    leader = new PipelineHarness();
    cosigner = new PipelineHarness(test_config(), true);
    episode = leader->request(walk_csv(61));
    const Answer a = leader->pipeline->submit_episode(episode);
    ASSERT_EQ(a.status, 201) << a.body.dump();
    accepted = a.body;
  }
  static void TearDownTestSuite() {
    delete leader;
    delete cosigner;
    leader = cosigner = nullptr;
  }

  // The leader's proposal for `ep`, with the device binding it would forward.
  static json proposal(const json& ep, const json& binding) {
    return {{"episode", ep}, {"deviceBinding", binding}, {"attestation", accepted["typedData"]},
            {"digest", accepted["digest"]}, {"novelty", nullptr}};
  }
  static json genuine_binding() { return leader->binding_document(leader->device, leader->contributor, leader->contributor); }

  static void expect_refused(const json& body, int status, const std::string& error, const std::string& field) {
    const std::string before = cosigner->state();
    const auto made = cosigner->signer->signatures_made();
    const Answer a = cosigner->pipeline->cosign_attestation(body);
    EXPECT_EQ(a.status, status) << a.body.dump();
    EXPECT_EQ(a.body.value("error", ""), error) << a.body.dump();
    EXPECT_EQ(a.body.value("field", "?"), field) << a.body.dump();
    EXPECT_TRUE(a.body.contains("detail"));
    EXPECT_EQ(cosigner->state(), before);
    EXPECT_EQ(cosigner->signer->signatures_made(), made);
  }
};
PipelineHarness* CosignProvenance::leader = nullptr;
PipelineHarness* CosignProvenance::cosigner = nullptr;
json CosignProvenance::episode;
json CosignProvenance::accepted;

TEST_F(CosignProvenance, SubmissionSignedByAnUnboundKeyIsRefused) {
  // A compromised leader re-signs the episode with a key of its own: the attestation (which does not cover
  // the submission signature) is unchanged, the device is bound to nobody.
  const PrivateKey stranger = key_from_seed("leader's own key");
  expect_refused(proposal(leader->request(walk_csv(61), leader->now - 60, stranger), genuine_binding()), 403,
                 "device_not_bound", "episode.submissionSignature");
  // ...and forwards a binding of that key that the contributor never signed.
  expect_refused(proposal(leader->request(walk_csv(61), leader->now - 60, stranger),
                          leader->binding_document(stranger, leader->contributor, stranger)),
                 401, "invalid_binding_signature", "deviceBinding.signature");
  // A key that another contributor bound.
  const PrivateKey other = key_from_seed("other contributor");
  expect_refused(proposal(leader->request(walk_csv(61), leader->now - 60, stranger),
                          leader->binding_document(stranger, other, other)),
                 403, "device_contributor_mismatch", "episode.contributor");
  // No binding at all.
  json bare = proposal(episode, genuine_binding());
  bare.erase("deviceBinding");
  expect_refused(bare, 400, "missing_field", "deviceBinding");
}

TEST_F(CosignProvenance, CaptureWindowIsTheCosignersOwn) {
  // Signed by the genuine device, but captured long before this co-signer's clock allows.
  const auto too_old = leader->now - leader->config.episodes.max_capture_age_s - 1;
  expect_refused(proposal(leader->request(walk_csv(61), too_old, leader->device), genuine_binding()), 403,
                 "capture_too_old", "episode.capturedAt");
}

TEST_F(CosignProvenance, GenuineProposalIsSignedAndItsBindingRecorded) {
  const Answer a = cosigner->pipeline->cosign_attestation(proposal(episode, genuine_binding()));
  ASSERT_EQ(a.status, 200) << a.body.dump();
  EXPECT_EQ(a.body["digest"], accepted["digest"]);
  EXPECT_EQ(cosigner->count("SELECT COUNT(*) FROM devices"), 1);
  EXPECT_EQ(cosigner->registry->device_contributor(leader->device.address()).value(), leader->contributor.address());
}

// A leader (m = 2 of {its key, the co-signer's}) and one co-signer served over HTTP, which refuses (503,
// as while it restarts) whenever `cosigner_down` is set.
struct Quorum : ::testing::Test {
  PipelineHarness leader;
  PipelineHarness cosigner{test_config(), true};
  std::atomic<bool> cosigner_down{false};
  std::unique_ptr<http::Server> server;
  std::unique_ptr<Pipeline> pipeline;  // the leader's quorum pipeline
  registry::OracleSet oracles{{leader.oracle.address(), key_from_seed("cosigner").address()}, 2};

  void SetUp() override {
    const std::string key = "leader-ingest-key-0123456789abcdef";
    ASSERT_TRUE(cosigner.registry->add_api_key("leader", registry::Role::ingest, key, cosigner.now).ok());
    http::ServerDeps deps;
    deps.config.listen = "127.0.0.1:0";
    deps.config.validator_workers = 1;
    deps.config.checkpoint_interval_s = 86400;
    deps.registry = cosigner.registry.get();
    deps.gate = shared_gate().get();
    deps.episodes = http::episode_backend(*cosigner.pipeline);
    deps.episodes.cosign_attestation = [this](const json& body) {
      if (cosigner_down) return error_answer(503, "not_ready", "restarting");
      return cosigner.pipeline->cosign_attestation(body);
    };
    deps.clock = [this] { return cosigner.now; };
    server = http::Server::start(std::move(deps)).value();
    const std::string key_file = leader.dir.file("cosigner.key");
    std::ofstream(key_file) << key;
    ASSERT_EQ(::chmod(key_file.c_str(), 0600), 0);
    leader.config.quorum.m = oracles.quorum;
    leader.config.quorum.oracles = oracles.members;
    leader.config.quorum.cosigners = {{"http://127.0.0.1:" + std::to_string(server->port()), key_file}};
    leader.config.quorum.timeout_ms = 60000;  // a loaded machine runs the co-signer's gate slowly
    auto client = CosignClient::create(leader.config.quorum, leader.oracle.address()).value();
    pipeline = leader.make_pipeline(leader.signer, QuorumRole{client, ""});
  }
  void TearDown() override { server->shutdown(); }

  json with_embedding(const std::string& csv) const {
    json req = leader.request(csv);
    req["embedding"] = {1.0, 2.0};
    return req;
  }
};

// The attempt reserves N = 1 (an empty corpus) and fails: the co-signer is down. Another episode with the
// same embedding is then accepted (N derived now would be 0, so another Q). The retry signs the reserved
// attestation, forwarding the reserved N, and the co-signer, which takes N from the leader and re-derives
// the rest, co-signs that same digest.
TEST_F(Quorum, RetryAfterTheCorpusChangedIsCosignedAsReserved) {
  const json first = with_embedding(walk_csv(73));
  cosigner_down = true;
  const Answer failed = pipeline->submit_episode(first);
  EXPECT_EQ(failed.status, 503) << failed.body.dump();
  EXPECT_EQ(failed.body["error"], "quorum_not_met") << failed.body.dump();
  const auto reserved =
      leader.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(walk_csv(73)).view()).value();
  ASSERT_TRUE(reserved.has_value());
  EXPECT_EQ(json::parse(reserved->message)["novelty"], 1.0);
  EXPECT_EQ(cosigner.signer->signatures_made(), 0u);

  cosigner_down = false;
  const Answer near = pipeline->submit_episode(with_embedding(walk_csv(74)));
  ASSERT_EQ(near.status, 201) << near.body.dump();

  leader.now += 120;
  cosigner.now += 120;
  const Answer retry = pipeline->submit_episode(first);
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(retry.body["digest"], reserved->digest.hex());
  EXPECT_EQ(retry.body["typedData"]["message"]["timestamp"], kNow);
  EXPECT_EQ(retry.body["typedData"]["message"]["qualityBps"], near.body["typedData"]["message"]["qualityBps"]);
  std::vector<Signature> sigs;
  for (const auto& s : retry.body["signatures"]) sigs.push_back(Signature::from_hex(s.get<std::string>()).value());
  const auto q = registry::check_quorum(reserved->digest, sigs, oracles);
  EXPECT_TRUE(q.met());
  EXPECT_EQ(q.signers.size(), 2u);
  const auto cosigned =
      cosigner.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(walk_csv(73)).view()).value();
  ASSERT_TRUE(cosigned.has_value());
  EXPECT_EQ(cosigned->digest, reserved->digest);
  for (const auto& e : leader.registry->eligibility(leader.contributor.address()).value()) {
    if (e.episode_hash == csv_hash(walk_csv(73))) {
      EXPECT_EQ(e.novelty, 1.0);
    }
  }
}

}  // namespace
