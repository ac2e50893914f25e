#include "han/eip712/oracle_types.h"

#include <cmath>

#include "han/eip712/hash.h"
#include "han/eip712/typed_data.h"
#include "oracle_schema.h"
#include "typed_values.h"

namespace han::eip712 {
namespace {

using detail::BigInt;
using nlohmann::json;

// round_half_away, then clamped into [0, max]; NaN (no measurement) counts as 0.
std::uint64_t round_clamped(double x, double max) {
  if (std::isnan(x)) return 0;
  double r = round_half_away(x);
  if (r <= 0) return 0;
  if (r >= max) return static_cast<std::uint64_t>(max);
  return static_cast<std::uint64_t>(r);
}

json uint_json(std::uint64_t v) { return detail::uint_json(BigInt(v)); }

json document(const char* primary, json message, const Domain& d) {
  return {{"types", detail::oracle_types_json(primary)},
          {"primaryType", primary},
          {"domain", domain_json(d)},
          {"message", std::move(message)}};
}

// Word encoders for the fast digests (the generic encoder gives the same words; tests compare them).
void put_uint(Bytes& enc, std::uint64_t v) { append(enc, to_be32(uint256(v)).view()); }
void put_address(Bytes& enc, const Address& a) {
  Bytes32 w;
  std::copy(a.bytes.begin(), a.bytes.end(), w.bytes.begin() + 12);
  append(enc, w.view());
}
Bytes start(const char* type) {
  Bytes enc;
  enc.reserve(32 * 9);
  append(enc, detail::oracle_type_hash(type).view());
  return enc;
}

Bytes32 struct_hash_of(const PhysicsMetrics& p) {
  Bytes enc = start("PhysicsMetrics");
  put_uint(enc, p.survived ? 1 : 0);
  put_uint(enc, p.tracked_ms);
  put_uint(enc, p.mpjpe_micrometers);
  put_uint(enc, p.foot_skate_micrometers_per_second);
  put_uint(enc, p.residual_bps);
  put_uint(enc, p.assist_bps);
  return keccak256(enc);
}

}  // namespace

json physics_json(const PhysicsMetrics& p) {
  return {{"survived", p.survived},
          {"trackedMs", p.tracked_ms},
          {"mpjpeMicrometers", p.mpjpe_micrometers},
          {"footSkateMicrometersPerSecond", p.foot_skate_micrometers_per_second},
          {"residualBps", p.residual_bps},
          {"assistBps", p.assist_bps}};
}

double round_half_away(double x) { return std::round(x); }  // std::round rounds halves away from zero

std::uint16_t quality_bps(double q) {
  if (std::isnan(q)) return 0;
  return static_cast<std::uint16_t>(round_clamped(std::clamp(q, 0.0, 1.0) * 10000.0, 10000.0));
}

Bytes32 task_id(std::string_view canonical_task_name) { return keccak256(canonical_task_name); }

PhysicsMetrics PhysicsMetrics::from_gate(bool survived, double tracked_s, double mpjpe_mm, double foot_skate_cm_s,
                                         double residual_g_mean, double assist_g_mean) {
  constexpr double kU32 = 4294967295.0;
  constexpr double kU16 = 65535.0;
  PhysicsMetrics p;
  p.survived = survived;
  p.tracked_ms = static_cast<std::uint32_t>(round_clamped(tracked_s * 1000.0, kU32));
  p.mpjpe_micrometers = static_cast<std::uint32_t>(round_clamped(mpjpe_mm * 1000.0, kU32));
  p.foot_skate_micrometers_per_second = static_cast<std::uint32_t>(round_clamped(foot_skate_cm_s * 10000.0, kU32));
  p.residual_bps = static_cast<std::uint16_t>(round_clamped(residual_g_mean * 10000.0, kU16));
  p.assist_bps = static_cast<std::uint16_t>(round_clamped(assist_g_mean * 10000.0, kU16));
  return p;
}

json domain_json(const Domain& d) {
  return {{"name", d.name},
          {"version", d.version},
          {"chainId", detail::uint_json(BigInt(d.chain_id))},
          {"verifyingContract", d.verifying_contract.checksummed()}};
}

Bytes32 domain_separator(const Domain& d) {
  Bytes enc = start("EIP712Domain");
  append(enc, keccak256(std::string_view(d.name)).view());
  append(enc, keccak256(std::string_view(d.version)).view());
  append(enc, to_be32(d.chain_id).view());
  put_address(enc, d.verifying_contract);
  return keccak256(enc);
}

json to_typed_data(const MotionAttestation& a, const Domain& d) {
  return document("MotionAttestation",
                  {{"episodeHash", a.episode_hash.hex()},
                   {"contributor", a.contributor.checksummed()},
                   {"taskId", a.task_id.hex()},
                   {"qualityBps", a.quality_bps},
                   {"physics", physics_json(a.physics)},
                   {"band", a.band},
                   {"validatorId", a.validator_id.hex()},
                   {"timestamp", uint_json(a.timestamp)}},
                  d);
}

json to_typed_data(const EpisodeSubmission& s, const Domain& d) {
  return document("EpisodeSubmission",
                  {{"episodeHash", s.episode_hash.hex()},
                   {"contributor", s.contributor.checksummed()},
                   {"taskId", s.task_id.hex()},
                   {"capturedAt", uint_json(s.captured_at)}},
                  d);
}

json to_typed_data(const DeviceBinding& b, const Domain& d) {
  return document("DeviceBinding",
                  {{"device", b.device.checksummed()},
                   {"contributor", b.contributor.checksummed()},
                   {"boundAt", uint_json(b.bound_at)}},
                  d);
}

json to_typed_data(const LogCheckpoint& c, const Domain& d) {
  return document(
      "LogCheckpoint",
      {{"treeSize", uint_json(c.tree_size)}, {"rootHash", c.root_hash.hex()}, {"timestamp", uint_json(c.timestamp)}},
      d);
}

Bytes32 struct_hash(const MotionAttestation& a) {
  Bytes enc = start("MotionAttestation");
  append(enc, a.episode_hash.view());
  put_address(enc, a.contributor);
  append(enc, a.task_id.view());
  put_uint(enc, a.quality_bps);
  append(enc, struct_hash_of(a.physics).view());
  put_uint(enc, a.band);
  append(enc, a.validator_id.view());
  put_uint(enc, a.timestamp);
  return keccak256(enc);
}

Bytes32 struct_hash(const EpisodeSubmission& s) {
  Bytes enc = start("EpisodeSubmission");
  append(enc, s.episode_hash.view());
  put_address(enc, s.contributor);
  append(enc, s.task_id.view());
  put_uint(enc, s.captured_at);
  return keccak256(enc);
}

Bytes32 struct_hash(const DeviceBinding& b) {
  Bytes enc = start("DeviceBinding");
  put_address(enc, b.device);
  put_address(enc, b.contributor);
  put_uint(enc, b.bound_at);
  return keccak256(enc);
}

Bytes32 struct_hash(const LogCheckpoint& c) {
  Bytes enc = start("LogCheckpoint");
  put_uint(enc, c.tree_size);
  append(enc, c.root_hash.view());
  put_uint(enc, c.timestamp);
  return keccak256(enc);
}

Bytes32 digest(const MotionAttestation& a, const Domain& d) {
  return eip712_digest(domain_separator(d), struct_hash(a));
}
Bytes32 digest(const EpisodeSubmission& s, const Domain& d) {
  return eip712_digest(domain_separator(d), struct_hash(s));
}
Bytes32 digest(const DeviceBinding& b, const Domain& d) { return eip712_digest(domain_separator(d), struct_hash(b)); }
Bytes32 digest(const LogCheckpoint& c, const Domain& d) { return eip712_digest(domain_separator(d), struct_hash(c)); }

}  // namespace han::eip712
