// from_typed_data for the SPEC §3 structs: the generic encoder checks the values strictly, then the fields
// are read out; primaryType, types and domain must be exactly the expected ones.
#include "han/eip712/oracle_types.h"
#include "han/eip712/typed_data.h"
#include "oracle_schema.h"
#include "typed_values.h"

namespace han::eip712 {
namespace {

using detail::BigInt;
using nlohmann::json;

Status check_domain(const json& domain, const Domain& expected) {
  auto mismatch = [](const char* field) {
    return make_error("domain_mismatch", "domain differs from the configured one", std::string("domain.") + field);
  };
  for (const char* key : {"name", "version", "chainId", "verifyingContract"})
    if (!domain.contains(key))
      return make_error("missing_field", "the oracle domain needs all four fields", std::string("domain.") + key);
  if (domain["name"] != expected.name) return mismatch("name");
  if (domain["version"] != expected.version) return mismatch("version");
  auto chain = detail::parse_integer(domain["chainId"], "domain.chainId");
  if (!chain) return chain.error();
  if (*chain != BigInt(expected.chain_id)) return mismatch("chainId");
  auto contract = detail::parse_address_field(domain["verifyingContract"], "domain.verifyingContract");
  if (!contract) return contract.error();
  if (*contract != expected.verifying_contract) return mismatch("verifyingContract");
  return ok_status();
}

// Validates the whole document and returns its message.
Result<json> checked_message(const json& doc, const std::string& primary, const Domain& expected) {
  if (!doc.is_object() || !doc.contains("primaryType") || doc["primaryType"] != primary)
    return make_error("invalid_typed_data", "primaryType must be " + primary, "primaryType");
  // EIP712Domain may be left out, as ethers does; the rest must be exactly the SPEC §3 definitions.
  json expected_types = detail::oracle_types_json(primary);
  if (doc.contains("types") && doc["types"].is_object() && !doc["types"].contains("EIP712Domain"))
    expected_types.erase("EIP712Domain");
  if (!doc.contains("types") || doc["types"] != expected_types)
    return make_error("invalid_type", "types must be exactly the SPEC §3 definitions of " + primary, "types");
  if (auto hashes = hash_typed_data(doc); !hashes) return hashes.error();
  if (auto st = check_domain(doc["domain"], expected); !st) return st.error();
  return doc["message"];
}

Result<Bytes32> bytes32_at(const json& obj, const std::string& key, const std::string& path) {
  auto b = detail::parse_fixed_bytes(obj[key], 32, path + "." + key);
  if (!b) return b.error();
  return Bytes32::from_span(*b);
}

Result<Address> address_at(const json& obj, const std::string& key, const std::string& path) {
  return detail::parse_address_field(obj[key], path + "." + key);
}

Result<std::uint64_t> uint_at(const json& obj, const std::string& key, unsigned bits, const std::string& path) {
  return detail::parse_uint_field(obj[key], bits, path + "." + key);
}

Result<PhysicsMetrics> physics_from(const json& p) {
  const std::string at = "message.physics";
  PhysicsMetrics out;
  out.survived = p["survived"].get<bool>();  // a bool was already checked by hash_typed_data
  auto tracked = uint_at(p, "trackedMs", 32, at);
  auto mpjpe = uint_at(p, "mpjpeMicrometers", 32, at);
  auto skate = uint_at(p, "footSkateMicrometersPerSecond", 32, at);
  auto residual = uint_at(p, "residualBps", 16, at);
  auto assist = uint_at(p, "assistBps", 16, at);
  for (const auto* r : {&tracked, &mpjpe, &skate, &residual, &assist})
    if (!*r) return r->error();
  out.tracked_ms = static_cast<std::uint32_t>(*tracked);
  out.mpjpe_micrometers = static_cast<std::uint32_t>(*mpjpe);
  out.foot_skate_micrometers_per_second = static_cast<std::uint32_t>(*skate);
  out.residual_bps = static_cast<std::uint16_t>(*residual);
  out.assist_bps = static_cast<std::uint16_t>(*assist);
  return out;
}

}  // namespace

Result<MotionAttestation> motion_attestation_from_typed_data(const json& doc, const Domain& expected) {
  auto msg = checked_message(doc, "MotionAttestation", expected);
  if (!msg) return msg.error();
  const json& m = *msg;
  auto episode = bytes32_at(m, "episodeHash", "message");
  auto task = bytes32_at(m, "taskId", "message");
  auto validator = bytes32_at(m, "validatorId", "message");
  auto contributor = address_at(m, "contributor", "message");
  auto quality = uint_at(m, "qualityBps", 16, "message");
  auto band = uint_at(m, "band", 8, "message");
  auto timestamp = uint_at(m, "timestamp", 64, "message");
  auto physics = physics_from(m["physics"]);
  for (const auto* r : {&episode, &task, &validator})
    if (!*r) return r->error();
  for (const auto* r : {&quality, &band, &timestamp})
    if (!*r) return r->error();
  if (!contributor) return contributor.error();
  if (!physics) return physics.error();
  MotionAttestation a;
  a.episode_hash = *episode;
  a.contributor = *contributor;
  a.task_id = *task;
  a.quality_bps = static_cast<std::uint16_t>(*quality);
  a.physics = *physics;
  a.band = static_cast<std::uint8_t>(*band);
  a.validator_id = *validator;
  a.timestamp = *timestamp;
  return a;
}

Result<EpisodeSubmission> episode_submission_from_typed_data(const json& doc, const Domain& expected) {
  auto msg = checked_message(doc, "EpisodeSubmission", expected);
  if (!msg) return msg.error();
  auto episode = bytes32_at(*msg, "episodeHash", "message");
  auto contributor = address_at(*msg, "contributor", "message");
  auto task = bytes32_at(*msg, "taskId", "message");
  auto captured = uint_at(*msg, "capturedAt", 64, "message");
  if (!episode) return episode.error();
  if (!contributor) return contributor.error();
  if (!task) return task.error();
  if (!captured) return captured.error();
  return EpisodeSubmission{*episode, *contributor, *task, *captured};
}

Result<DeviceBinding> device_binding_from_typed_data(const json& doc, const Domain& expected) {
  auto msg = checked_message(doc, "DeviceBinding", expected);
  if (!msg) return msg.error();
  auto device = address_at(*msg, "device", "message");
  auto contributor = address_at(*msg, "contributor", "message");
  auto bound = uint_at(*msg, "boundAt", 64, "message");
  if (!device) return device.error();
  if (!contributor) return contributor.error();
  if (!bound) return bound.error();
  return DeviceBinding{*device, *contributor, *bound};
}

Result<LogCheckpoint> log_checkpoint_from_typed_data(const json& doc, const Domain& expected) {
  auto msg = checked_message(doc, "LogCheckpoint", expected);
  if (!msg) return msg.error();
  auto size = uint_at(*msg, "treeSize", 64, "message");
  auto root = bytes32_at(*msg, "rootHash", "message");
  auto timestamp = uint_at(*msg, "timestamp", 64, "message");
  if (!size) return size.error();
  if (!root) return root.error();
  if (!timestamp) return timestamp.error();
  return LogCheckpoint{*size, *root, *timestamp};
}

}  // namespace han::eip712
