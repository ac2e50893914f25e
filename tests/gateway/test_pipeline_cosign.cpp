// A co-signer re-runs SPEC §2 step 3 on the leader's proposal (docs/chain.md "Quorum"): the device's
// submission signature must recover to a device that the contributor-signed binding the leader forwards
// (or the co-signer's own registry) binds to exactly this contributor, within this node's capture window.
// A refusal is 4xx naming the field, and the co-signer records and signs nothing. One leader episode (a
// short clip, one gate run) gives a genuine proposal; only the last case runs the co-signer's gate.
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

}  // namespace
