// SPEC §3 structs: rounding rules, the fast digests against the generic encoder, strict from_typed_data.
#include <gtest/gtest.h>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/typed_data.h"

using namespace han;
using namespace han::eip712;
using nlohmann::json;

namespace {

Domain test_domain() {
  Domain d;
  d.verifying_contract = *Address::parse("0x5FbDB2315678afecb367f032d93F642f64180aa3");
  return d;
}

MotionAttestation sample() {
  MotionAttestation a;
  a.episode_hash = keccak256(std::string_view("episode"));
  a.contributor = *Address::parse("0x70997970C51812dc3A010C7d01b50e0d17dc79C8");
  a.task_id = task_id("walk_forward");
  a.quality_bps = quality_bps(0.8765);
  a.physics = PhysicsMetrics::from_gate(true, 12.3456, 23.4567, 1.23456, 0.01234, 0.00005);
  a.band = 2;
  a.validator_id = keccak256(std::string_view("validator"));
  a.timestamp = 1700000000;
  return a;
}

}  // namespace

TEST(OracleTypes, RoundingHalfAwayFromZeroAndCaps) {
  EXPECT_EQ(round_half_away(2.5), 3.0);
  EXPECT_EQ(round_half_away(-2.5), -3.0);
  EXPECT_EQ(round_half_away(0.49999), 0.0);
  EXPECT_EQ(quality_bps(0.87655), 8766);
  EXPECT_EQ(quality_bps(1.7), 10000);
  EXPECT_EQ(quality_bps(-0.2), 0);
  PhysicsMetrics p = PhysicsMetrics::from_gate(false, 1.2345, 0.0125, 0.00005, 7.5, -0.1);
  EXPECT_EQ(p.tracked_ms, 1235u);                      // 1234.5 → 1235
  EXPECT_EQ(p.mpjpe_micrometers, 13u);                 // 12.5 → 13
  EXPECT_EQ(p.foot_skate_micrometers_per_second, 1u);  // 0.5 → 1
  EXPECT_EQ(p.residual_bps, 65535);                    // 75000 capped
  EXPECT_EQ(p.assist_bps, 0);
  EXPECT_EQ(PhysicsMetrics::from_gate(true, std::nan(""), 0, 0, 0, 0).tracked_ms, 0u);
}

TEST(OracleTypes, TaskIdIsKeccakOfName) {
  EXPECT_EQ(task_id(""), keccak256(std::string_view("")));
  EXPECT_EQ(task_id("walk_forward").hex(), keccak256(std::string_view("walk_forward")).hex());
}

TEST(OracleTypes, FastDigestsEqualGenericEncoder) {
  Domain d = test_domain();
  MotionAttestation a = sample();
  auto generic = hash_typed_data(to_typed_data(a, d));
  ASSERT_TRUE(generic.ok()) << generic.error().field;
  EXPECT_EQ(generic->domain_separator, domain_separator(d));
  EXPECT_EQ(generic->struct_hash, struct_hash(a));
  EXPECT_EQ(generic->digest, digest(a, d));

  EpisodeSubmission s{a.episode_hash, a.contributor, a.task_id, 1699999999};
  EXPECT_EQ(hash_typed_data(to_typed_data(s, d))->digest, digest(s, d));
  DeviceBinding b{*Address::parse("0x3C44CdDdB6a900fa2b585dd299e03d12FA4293BC"), a.contributor, 1699990000};
  EXPECT_EQ(hash_typed_data(to_typed_data(b, d))->digest, digest(b, d));
  LogCheckpoint c{42, keccak256(std::string_view("root")), 1700000001};
  EXPECT_EQ(hash_typed_data(to_typed_data(c, d))->digest, digest(c, d));
  // A uint64 beyond 2^53−1 travels as a decimal string and still hashes the same.
  c.tree_size = 18446744073709551615ULL;
  json doc = to_typed_data(c, d);
  EXPECT_TRUE(doc["message"]["treeSize"].is_string());
  EXPECT_EQ(hash_typed_data(doc)->digest, digest(c, d));
}

TEST(OracleTypes, EncodeTypeIsSpecText) {
  json doc = to_typed_data(sample(), test_domain());
  EXPECT_EQ(*encode_type(doc["types"], "MotionAttestation"),
            "MotionAttestation(bytes32 episodeHash,address contributor,bytes32 taskId,uint16 qualityBps,"
            "PhysicsMetrics physics,uint8 band,bytes32 validatorId,uint64 timestamp)"
            "PhysicsMetrics(bool survived,uint32 trackedMs,uint32 mpjpeMicrometers,"
            "uint32 footSkateMicrometersPerSecond,uint16 residualBps,uint16 assistBps)");
}

TEST(OracleTypes, RoundTripThroughTypedData) {
  Domain d = test_domain();
  MotionAttestation a = sample();
  auto back = motion_attestation_from_typed_data(to_typed_data(a, d), d);
  ASSERT_TRUE(back.ok()) << back.error().code << " " << back.error().field;
  EXPECT_EQ(digest(*back, d), digest(a, d));
  EXPECT_EQ(back->physics.tracked_ms, a.physics.tracked_ms);
  EXPECT_EQ(back->contributor, a.contributor);

  EpisodeSubmission s{a.episode_hash, a.contributor, a.task_id, 5};
  EXPECT_EQ(episode_submission_from_typed_data(to_typed_data(s, d), d)->captured_at, 5u);
  DeviceBinding b{a.contributor, a.contributor, 6};
  EXPECT_EQ(device_binding_from_typed_data(to_typed_data(b, d), d)->bound_at, 6u);
  LogCheckpoint c{7, a.task_id, 8};
  EXPECT_EQ(log_checkpoint_from_typed_data(to_typed_data(c, d), d)->tree_size, 7u);
}

TEST(OracleTypes, FromTypedDataIsStrict) {
  Domain d = test_domain();
  json doc = to_typed_data(sample(), d);

  json bad = doc;
  bad["message"]["physics"]["trackedMs"] = 4294967296LL;
  auto r = motion_attestation_from_typed_data(bad, d);
  EXPECT_EQ(r.error().code, "out_of_range");
  EXPECT_EQ(r.error().field, "message.physics.trackedMs");

  bad = doc;
  bad["message"]["physics"].erase("assistBps");
  EXPECT_EQ(motion_attestation_from_typed_data(bad, d).error().field, "message.physics.assistBps");

  bad = doc;
  bad["primaryType"] = "PhysicsMetrics";
  EXPECT_EQ(motion_attestation_from_typed_data(bad, d).error().code, "invalid_typed_data");

  bad = doc;
  bad["types"]["PhysicsMetrics"][1]["type"] = "uint64";
  EXPECT_EQ(motion_attestation_from_typed_data(bad, d).error().code, "invalid_type");

  bad = doc;
  bad["types"].erase("EIP712Domain");  // allowed, as ethers leaves it out
  EXPECT_TRUE(motion_attestation_from_typed_data(bad, d).ok());
  bad["domain"].erase("version");
  EXPECT_EQ(motion_attestation_from_typed_data(bad, d).error().field, "domain.version");

  Domain other = d;
  other.chain_id = 1;
  EXPECT_EQ(motion_attestation_from_typed_data(doc, other).error().field, "domain.chainId");
  EXPECT_EQ(episode_submission_from_typed_data(doc, d).error().code, "invalid_typed_data");
}
