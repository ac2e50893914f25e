// The episode pipeline end to end on the real gate and a real SQLite file: accept, duplicate, signing
// record (retry after an interrupted attempt, conflicting digest), rejection, over capacity.
#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <thread>

#include "han/registry/merkle.h"
#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

// The answer's typed data, digest and signature, checked independently of the pipeline's own bookkeeping.
void expect_verifiable(const json& body, const Address& oracle, const eip712::Domain& domain) {
  const auto att = eip712::motion_attestation_from_typed_data(body["typedData"], domain).value();
  const Bytes32 digest = eip712::digest(att, domain);
  EXPECT_EQ(body["digest"], digest.hex());
  ASSERT_EQ(body["signatures"].size(), 1u);
  const auto sig = Signature::from_hex(body["signatures"][0].get<std::string>()).value();
  EXPECT_EQ(recover_signer(digest, sig).value(), oracle);
  const json& p = body["inclusionProof"];
  std::vector<Bytes> proof;
  for (const auto& h : p["proof"]) proof.push_back(from_hex(h.get<std::string>()).value());
  const Bytes leaf = from_hex(p["leaf_hash"].get<std::string>()).value();
  Bytes leaf_input{0x00};
  leaf_input.insert(leaf_input.end(), digest.view().begin(), digest.view().end());
  EXPECT_EQ(Bytes32::from_hex(p["leaf_hash"].get<std::string>()).value(), sha256(leaf_input));  // RFC 6962 leaf
  EXPECT_TRUE(registry::merkle::verify_inclusion(p["leaf_index"], p["tree_size"], leaf, proof,
                                                 from_hex(p["root"].get<std::string>()).value())
                  .ok());
}

TEST(PipelineAccept, WalkEndToEndThenDuplicate) {
  PipelineHarness h;
  json req = h.request(walk_csv());
  req["embedding"] = {0.1, 0.2, 0.3};
  const Answer first = h.pipeline->submit_episode(req);
  ASSERT_EQ(first.status, 201) << first.body.dump();
  expect_verifiable(first.body, h.oracle.address(), h.registry->config().domain);
  const json& msg = first.body["typedData"]["message"];
  EXPECT_EQ(msg["episodeHash"], csv_hash(walk_csv()).hex());
  EXPECT_EQ(msg["contributor"], h.contributor.address().checksummed());
  EXPECT_EQ(msg["timestamp"], kNow);
  EXPECT_EQ(msg["physics"]["trackedMs"], 10000);
  EXPECT_EQ(first.body["band"], msg["band"]);
  EXPECT_GE(first.body["band"].get<int>(), 3);
  EXPECT_EQ(first.body["logIndex"], 0);
  EXPECT_EQ(h.signer->signatures_made(), 1u);

  // Eligibility W = Q · w(task) · α(Δ) · m(band), with Q from Eq. 3 and 6 (N = 1: empty corpus).
  const auto e = h.registry->eligibility(h.contributor.address()).value();
  ASSERT_EQ(e.size(), 1u);
  const double q = 0.7 * (0.5 * 0.9 + 0.5 * 0.7) + 0.2 * 1.0 + 0.1 * 0.4;
  EXPECT_NEAR(e[0].quality, q, 1e-12);
  EXPECT_EQ(msg["qualityBps"], eip712::quality_bps(q));
  const double m = shared_gate()->config().bands.multipliers[first.body["band"].get<std::size_t>()];
  EXPECT_NEAR(e[0].weight, q * 1.0 * 1.0 * m, 1e-12);
  EXPECT_FALSE(e[0].over_capacity);
  ASSERT_TRUE(e[0].novelty.has_value());
  EXPECT_DOUBLE_EQ(*e[0].novelty, 1.0);

  // The same episode again (a new capture time, signed anew): 200, the same body, nothing recorded.
  const std::string before = h.state();
  h.now += 500;
  const Answer again = h.pipeline->submit_episode(h.request(walk_csv(), h.now - 10, h.device));
  EXPECT_EQ(again.status, 200);
  EXPECT_EQ(again.body, first.body);
  EXPECT_EQ(h.state(), before);
  EXPECT_EQ(h.signer->signatures_made(), 1u);

  // The read endpoint answers the same attestation; after a checkpoint its proof is against it.
  EXPECT_EQ(h.pipeline->attestation(msg["episodeHash"].get<std::string>()).body["digest"], first.body["digest"]);
  const Answer cp = h.pipeline->make_checkpoint();
  ASSERT_EQ(cp.status, 200) << cp.body.dump();
  EXPECT_EQ(cp.body["treeSize"], 1);
  EXPECT_EQ(h.signer->signatures_made(), 2u);
  EXPECT_EQ(h.pipeline->latest_checkpoint().body, cp.body);
  EXPECT_EQ(h.pipeline->attestation(msg["episodeHash"].get<std::string>()).body["checkpoint"], cp.body);
}

// A first attempt that reserved its digest but never signed (the key failed, as a crash would leave it):
// the retry, later, reuses the reservation's timestamp, so the one episode gets one digest.
TEST(PipelineAccept, RetryAfterInterruptedAttemptSignsTheReservedDigest) {
  PipelineHarness h;
  const std::string csv = walk_csv(61);
  auto keyless = h.make_pipeline(OracleSigner::from_keys({}));
  const Answer failed = keyless->submit_episode(h.request(csv));
  EXPECT_EQ(failed.status, 500);
  EXPECT_EQ(failed.body["error"], "no_oracle_key");
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM attestations"), 0);
  const auto reserved =
      h.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(csv).view()).value();
  ASSERT_TRUE(reserved.has_value());
  EXPECT_EQ(reserved->timestamp, kNow);

  h.now += 120;
  const Answer retry = h.pipeline->submit_episode(h.request(csv));
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(retry.body["typedData"]["message"]["timestamp"], kNow);
  EXPECT_EQ(retry.body["digest"], reserved->digest.hex());
  EXPECT_EQ(h.signer->signatures_made(), 1u);
}

// The first attempt reserved its digest and failed; meanwhile a nearer episode of the same task was
// accepted, so N and Q derived now would differ. The retry still signs the reserved attestation, and the
// accepted record holds the N it was derived from.
TEST(PipelineAccept, RetryAfterTheCorpusChangedSignsTheReservedAttestation) {
  PipelineHarness h;
  const std::string csv = walk_csv(66);
  json first = h.request(csv);
  first["embedding"] = {1.0, 2.0};
  auto keyless = h.make_pipeline(OracleSigner::from_keys({}));
  ASSERT_EQ(keyless->submit_episode(first).status, 500);
  const auto reserved =
      h.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(csv).view()).value();
  ASSERT_TRUE(reserved.has_value());

  json near = h.request(walk_csv(67));
  near["embedding"] = {1.0, 2.0};
  const Answer other = h.pipeline->submit_episode(near);
  ASSERT_EQ(other.status, 201) << other.body.dump();

  h.now += 120;
  const Answer retry = h.pipeline->submit_episode(first);
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(retry.body["digest"], reserved->digest.hex());
  EXPECT_EQ(retry.body["typedData"]["message"]["timestamp"], kNow);
  // Both were derived from the same (empty) corpus: the same Q, the same N recorded.
  EXPECT_EQ(retry.body["typedData"]["message"]["qualityBps"], other.body["typedData"]["message"]["qualityBps"]);
  const auto e = h.registry->eligibility(h.contributor.address()).value();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].novelty, e[1].novelty);
}

// The gate `shared_gate()` with other tracking gains and band multipliers: other metrics, other weights,
// another validatorId (an operator's reconfiguration between an attempt and its retry).
std::shared_ptr<const validator::Gate> reconfigured_gate() {
  validator::GateConfig c = shared_gate()->config();
  c.tracker.kp_per_limit = 3.0;
  for (double& m : c.bands.multipliers) m /= 2;
  return std::make_shared<const validator::Gate>(validator::Gate::create(shared_gate()->robot(), c).value());
}

validator::GateResult gate_run(const validator::Gate& gate, const std::string& csv) {
  validator::GateOptions options;
  options.keep_series = false;
  return gate.run(validator::parse_motion_csv(csv, 30, validator::MotionLimits{}).value(), options).value();
}

// The first attempt reserved its attestation and failed; the operator then reconfigured the gate: the
// reservation, the request (its submitted physics those of the reserved run) and the reconfigured pipeline.
struct ReservedThenReconfigured {
  PipelineHarness h;
  std::string csv = walk_csv(72);
  std::shared_ptr<const validator::Gate> gate = reconfigured_gate();
  validator::GateResult before = gate_run(*shared_gate(), csv);
  json req;
  std::optional<registry::SigningReservation> reserved;

  ReservedThenReconfigured() {
    const validator::GateResult after = gate_run(*gate, csv);
    EXPECT_NE(before.validator_id, after.validator_id);
    EXPECT_NE(before.mpjpe_mm, after.mpjpe_mm) << "the two gates must disagree for this test to mean anything";
    req = h.request(csv);
    req["physics"] = physics_json(eip712::PhysicsMetrics::from_gate(before.survived, before.tracked_s, before.mpjpe_mm,
                                                                    before.foot_skate_cm_s, before.residual_g_mean,
                                                                    before.assist_g_mean));
    EXPECT_EQ(h.make_pipeline(OracleSigner::from_keys({}))->submit_episode(req).status, 500);
    reserved = h.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(csv).view()).value();
    EXPECT_TRUE(reserved.has_value());
    h.now += 120;
  }
  // The reservation's message with `edit` applied, written back as an older version (or a bug) left it.
  void rewrite_message(const std::function<void(json&)>& edit) {
    json doc = json::parse(reserved->message);
    edit(doc);
    std::string text = doc.dump();
    for (std::size_t at = 0; (at = text.find('\'', at)) != std::string::npos; at += 2) text.insert(at, "'");
    ASSERT_TRUE(h.exec("UPDATE signing_record SET message = '" + text + "'"));
  }
  Answer retry() {
    auto upgraded = Pipeline::create({h.config, h.registry, gate, h.signer, [this] { return h.now; }}).value();
    return upgraded->submit_episode(req);
  }
  std::int64_t physics_flags() const {
    return h.count("SELECT COUNT(*) FROM episodes WHERE reasons LIKE '%submitted_physics_differs%'");
  }
};

// The retry signs the reserved attestation (the old validatorId) and records the metrics of the run it
// was derived from, the ones an auditor re-running that validatorId gets, not the new gate's; the
// submitted physics are compared with the signed ones too.
TEST(PipelineAccept, RetryOnAReconfiguredGateRecordsTheReservedRunsMetrics) {
  ReservedThenReconfigured t;
  const Answer retry = t.retry();
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(retry.body["digest"], t.reserved->digest.hex());
  EXPECT_EQ(retry.body["typedData"]["message"]["validatorId"], t.before.validator_id.hex());
  EXPECT_EQ(retry.body["metrics"], t.req["physics"]);
  EXPECT_EQ(t.h.real("SELECT tracked_s FROM episodes"), t.before.tracked_s);
  EXPECT_EQ(t.h.real("SELECT mpjpe_mm FROM episodes"), t.before.mpjpe_mm);
  EXPECT_EQ(t.h.real("SELECT foot_skate_cm_s FROM episodes"), t.before.foot_skate_cm_s);
  EXPECT_EQ(t.h.real("SELECT residual_fraction FROM episodes"), t.before.residual_g_mean);
  EXPECT_EQ(t.h.real("SELECT assist_fraction FROM episodes"), t.before.assist_g_mean);
  EXPECT_EQ(t.h.count("SELECT survived FROM episodes"), t.before.survived ? 1 : 0);
  EXPECT_EQ(t.physics_flags(), 0);
}

// A reservation that kept no metrics (before they were kept) records this run's, but the submitted
// physics are still compared with the signed ones, not with this run's.
TEST(PipelineAccept, RetryOfAReservationWithoutMetricsComparesWithTheSignedPhysics) {
  ReservedThenReconfigured t;
  t.rewrite_message([](json& doc) { doc.erase("metrics"); });
  const Answer retry = t.retry();
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(retry.body["digest"], t.reserved->digest.hex());
  EXPECT_EQ(t.physics_flags(), 0);
}

// The retry records the weight of the reserved run: Q · w(task) · α(Δ) · m(band) with the band schedule of
// the gate its validatorId stands for and the task weight it ran under, not the reconfigured gateway's.
TEST(PipelineAccept, RetryOnAReconfiguredGateRecordsTheReservedRunsWeight) {
  ReservedThenReconfigured t;
  t.h.config.quality.default_task_weight = 0.25;
  const Answer retry = t.retry();
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  const auto band = retry.body["band"].get<std::size_t>();
  const double reserved_m = shared_gate()->config().bands.multipliers[band];
  ASSERT_NE(reserved_m, t.gate->config().bands.multipliers[band]);
  const auto e = t.h.registry->eligibility(t.h.contributor.address()).value();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].weight, e[0].quality * 1.0 * 1.0 * reserved_m);
}

// A reservation that kept no weight (before it was kept) records this configuration's for the reserved band.
TEST(PipelineAccept, RetryOfAReservationWithoutWeightRecordsThisConfigurationsWeight) {
  ReservedThenReconfigured t;
  t.rewrite_message([](json& doc) { doc.erase("weight"); });
  t.h.config.quality.default_task_weight = 0.25;
  const Answer retry = t.retry();
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  const auto band = retry.body["band"].get<std::size_t>();
  const auto e = t.h.registry->eligibility(t.h.contributor.address()).value();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].weight, e[0].quality * 0.25 * 1.0 * t.gate->config().bands.multipliers[band]);
}

// A non-finite metric is kept as a word (JSON has no NaN or infinity) and recorded as that number.
TEST(PipelineAccept, ReservedMetricsKeepNonFiniteValues) {
  ReservedThenReconfigured t;
  t.rewrite_message([](json& doc) { doc["metrics"]["footSkateCmS"] = "Infinity"; });
  const Answer retry = t.retry();
  ASSERT_EQ(retry.status, 201) << retry.body.dump();
  EXPECT_EQ(t.h.real("SELECT foot_skate_cm_s FROM episodes"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.h.real("SELECT mpjpe_mm FROM episodes"), t.before.mpjpe_mm);
}

// A retry with other scores, or another contributor's request, for an episode reserved: 409 naming the field.
TEST(PipelineAccept, RetryThatIsNotTheReservedRequestIsRefusedNamingTheField) {
  PipelineHarness h;
  const std::string csv = walk_csv(68);
  auto keyless = h.make_pipeline(OracleSigner::from_keys({}));
  ASSERT_EQ(keyless->submit_episode(h.request(csv)).status, 500);
  json higher = h.request(csv);
  higher["scores"]["V1"] = 1.0;
  const Answer rescored = h.pipeline->submit_episode(higher);
  EXPECT_EQ(rescored.status, 409) << rescored.body.dump();
  EXPECT_EQ(rescored.body["error"], "reservation_differs");
  EXPECT_EQ(rescored.body["field"], "scores");
  h.contributor = key_from_seed("another contributor");
  const PrivateKey dev = key_from_seed("another device");
  h.bind(dev, h.contributor);
  const Answer a = h.pipeline->submit_episode(h.request(csv, h.now - 60, dev));
  EXPECT_EQ(a.status, 409) << a.body.dump();
  EXPECT_EQ(a.body["error"], "reservation_differs");
  EXPECT_EQ(a.body["field"], "contributor");
  EXPECT_EQ(h.signer->signatures_made(), 0u);
}

// Two instances on one database, the second's clock 7 s and more ahead. The second reads no attestation
// and no reservation, then (its clock read for the timestamp) the first instance handles the same episode.
// Which read that is, is found on an episode of the second's own, not assumed: each read returns another
// second, so the attestation's timestamp names the read it came from.
struct TwoInstances {
  PipelineHarness h;
  std::shared_ptr<registry::Registry> registry2 =
      registry::Registry::open(h.dir.file("r.db"), h.config.registry).value();
  std::vector<std::uint64_t> reads;  // what the second's clock returned, in order
  std::size_t meanwhile_at = 0;      // the read (1-based) that runs `meanwhile`
  std::function<void()> meanwhile;
  bool meanwhile_ran = false;
  std::unique_ptr<Pipeline> second =
      Pipeline::create({h.config, registry2, shared_gate(), h.signer, [this] {
                          reads.push_back(h.now + 7 + reads.size());
                          if (reads.size() == meanwhile_at && meanwhile) {
                            meanwhile_ran = true;
                            meanwhile();
                          }
                          return reads.back();
                        }})
          .value();

  // Sets meanwhile_at to the read whose value became the timestamp of an episode the second signed alone.
  void find_the_timestamp_read() {
    reads.clear();
    const Answer alone = second->submit_episode(h.request(walk_csv(71)));
    ASSERT_EQ(alone.status, 201) << alone.body.dump();
    const auto stamp = alone.body["typedData"]["message"]["timestamp"].get<std::uint64_t>();
    const auto at = std::find(reads.begin(), reads.end(), stamp);
    ASSERT_NE(at, reads.end()) << "the timestamp is none of the clock's reads";
    meanwhile_at = static_cast<std::size_t>(at - reads.begin()) + 1;
    reads.clear();
  }
};

TEST(PipelineAccept, SecondInstanceAnswersTheFirstInstancesAttestation) {
  TwoInstances t;
  ASSERT_NO_FATAL_FAILURE(t.find_the_timestamp_read());
  const json req = t.h.request(walk_csv(69));
  Answer first;
  t.meanwhile = [&] { first = t.h.pipeline->submit_episode(req); };
  const Answer second = t.second->submit_episode(req);
  ASSERT_TRUE(t.meanwhile_ran);
  ASSERT_EQ(first.status, 201) << first.body.dump();
  ASSERT_EQ(second.status, 200) << second.body.dump();
  EXPECT_EQ(second.body["digest"], first.body["digest"]);
  EXPECT_EQ(second.body["typedData"]["message"]["timestamp"], kNow);
  EXPECT_EQ(t.h.count("SELECT COUNT(*) FROM log_leaves"), 2);  // this episode's and the second's own
}

// The first instance's attempt reserved and stopped (its key failed): the second signs that reservation.
TEST(PipelineAccept, SecondInstanceCompletesTheFirstInstancesReservation) {
  TwoInstances t;
  ASSERT_NO_FATAL_FAILURE(t.find_the_timestamp_read());
  const json req = t.h.request(walk_csv(70));
  auto keyless = t.h.make_pipeline(OracleSigner::from_keys({}));
  Answer first;
  t.meanwhile = [&] { first = keyless->submit_episode(req); };
  const Answer second = t.second->submit_episode(req);
  ASSERT_TRUE(t.meanwhile_ran);
  ASSERT_EQ(first.status, 500) << first.body.dump();
  ASSERT_EQ(second.status, 201) << second.body.dump();
  const auto reserved =
      t.h.registry->signing_reservation(registry::SigningKind::attestation, csv_hash(walk_csv(70)).view()).value();
  ASSERT_TRUE(reserved.has_value());
  EXPECT_EQ(second.body["digest"], reserved->digest.hex());
  EXPECT_EQ(second.body["typedData"]["message"]["timestamp"], kNow);
}

// Two near-copies of one motion (other episodeHashes, the same embedding) attempted at once on one
// gateway: the second is measured against the first, held while it runs, not against a corpus that holds
// neither yet (which gave both N = 1, and a near-duplicate the novelty of a new motion).
TEST(PipelineAccept, ConcurrentNearCopiesAreMeasuredAgainstEachOther) {
  TwoInstances t;
  ASSERT_NO_FATAL_FAILURE(t.find_the_timestamp_read());
  json first = t.h.request(walk_csv(75));
  first["embedding"] = {1.0, 2.0};
  json copy = t.h.request(walk_csv(76));
  copy["embedding"] = {1.0, 2.0};
  Answer during;
  t.meanwhile = [&] { during = t.second->submit_episode(copy); };
  const Answer a = t.second->submit_episode(first);
  ASSERT_TRUE(t.meanwhile_ran);
  ASSERT_EQ(a.status, 201) << a.body.dump();
  ASSERT_EQ(during.status, 201) << during.body.dump();
  std::map<Bytes32, std::optional<double>> novelty;
  for (const auto& e : t.h.registry->eligibility(t.h.contributor.address()).value()) novelty[e.episode_hash] = e.novelty;
  EXPECT_EQ(novelty[csv_hash(walk_csv(75))], 1.0);
  EXPECT_EQ(novelty[csv_hash(walk_csv(76))], 0.0);
}

// A different digest already reserved for this episodeHash: refused before the key is used.
TEST(PipelineAccept, ConflictingReservationIsRefusedBeforeSigning) {
  PipelineHarness h;
  const std::string csv = walk_csv(62);
  const Bytes32 other = keccak256(std::string_view("some other attestation"));
  ASSERT_TRUE(h.registry->reserve_signing(registry::SigningKind::attestation, csv_hash(csv).view(), other, kNow - 5).ok());
  const std::string before = h.state();
  const Answer a = h.pipeline->submit_episode(h.request(csv));
  EXPECT_EQ(a.status, 409);
  EXPECT_EQ(a.body["error"], "signing_conflict");
  EXPECT_EQ(h.signer->signatures_made(), 0u);
  EXPECT_EQ(h.state(), before);
}

// A 0.67 s motion is spam (d < 1 s): 422 with reasons, one rejection record however often it comes.
TEST(PipelineAccept, RejectionIsRecordedOnce) {
  PipelineHarness h;
  const std::string csv = walk_csv(21);
  const Answer first = h.pipeline->submit_episode(h.request(csv));
  ASSERT_EQ(first.status, 422) << first.body.dump();
  EXPECT_EQ(first.body["error"], "rejected");
  EXPECT_FALSE(first.body["reasons"].empty());
  const Answer second = h.pipeline->submit_episode(h.request(csv));
  EXPECT_EQ(second.status, 422);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM episodes WHERE status = 'rejected'"), 1);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM attestations"), 0);
  EXPECT_EQ(h.signer->signatures_made(), 0u);
}

// Base capacity 0: still validated and attested, weight 0, reason over_capacity. The same embedding as a
// stored one is (nearly) no novelty.
TEST(PipelineAccept, OverCapacityIsAttestedWithWeightZero) {
  GatewayConfig c = test_config();
  c.registry.ledger.base_capacity = 0;
  PipelineHarness h(c);
  json req = h.request(walk_csv(63));
  req["embedding"] = {1.0, 2.0};
  const Answer a = h.pipeline->submit_episode(req);
  ASSERT_EQ(a.status, 201) << a.body.dump();
  const auto e = h.registry->eligibility(h.contributor.address()).value();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].over_capacity);
  EXPECT_EQ(e[0].weight, 0.0);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM eligibility WHERE reasons LIKE '%over_capacity%'"), 1);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM embeddings"), 1);

  // A restarted pipeline rebuilds the index from the stored corpus: the same embedding is no novelty.
  auto restarted = h.make_pipeline(h.signer);
  json near = h.request(walk_csv(64));
  near["embedding"] = {1.0, 2.0};
  ASSERT_EQ(restarted->submit_episode(near).status, 201);
  const auto e2 = h.registry->eligibility(h.contributor.address()).value();
  ASSERT_EQ(e2.size(), 2u);
  for (const auto& r : e2) {
    if (r.episode_hash == csv_hash(walk_csv(64))) {
      EXPECT_NEAR(r.novelty.value(), 0.0, 1e-6);
      EXPECT_TRUE(r.near_duplicate);
    }
  }
}

// The same episode from 8 threads at once: one gate run's attestation, one leaf, one signature ever made;
// every answer carries the same digest (201 once, 200 for the rest).
TEST(PipelineAccept, ConcurrentCopiesOfOneEpisodeSignOnce) {
  PipelineHarness h;
  const json req = h.request(walk_csv(65));
  std::vector<Answer> answers(8);
  std::vector<std::thread> threads;
  for (auto& a : answers) threads.emplace_back([&] { a = h.pipeline->submit_episode(req); });
  for (auto& t : threads) t.join();
  int created = 0;
  for (const auto& a : answers) {
    ASSERT_TRUE(a.status == 201 || a.status == 200) << a.body.dump();
    created += a.status == 201;
    EXPECT_EQ(a.body["digest"], answers[0].body["digest"]);
  }
  EXPECT_EQ(created, 1);
  EXPECT_EQ(h.signer->signatures_made(), 1u);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM log_leaves"), 1);
  EXPECT_EQ(h.count("SELECT COUNT(*) FROM eligibility"), 1);
}

}  // namespace
