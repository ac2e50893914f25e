#include "oracle_schema.h"

#include <map>

#include "han/eip712/hash.h"
#include "han/eip712/typed_data.h"

namespace han::eip712::detail {
namespace {

using nlohmann::json;

// One place for the SPEC §3 signatures; everything else (types JSON, type hashes) derives from it.
const std::map<std::string, std::vector<std::pair<std::string, std::string>>>& definitions() {
  static const std::map<std::string, std::vector<std::pair<std::string, std::string>>> defs = {
      {"EIP712Domain",
       {{"name", "string"}, {"version", "string"}, {"chainId", "uint256"}, {"verifyingContract", "address"}}},
      {"PhysicsMetrics",
       {{"survived", "bool"},
        {"trackedMs", "uint32"},
        {"mpjpeMicrometers", "uint32"},
        {"footSkateMicrometersPerSecond", "uint32"},
        {"residualBps", "uint16"},
        {"assistBps", "uint16"}}},
      {"MotionAttestation",
       {{"episodeHash", "bytes32"},
        {"contributor", "address"},
        {"taskId", "bytes32"},
        {"qualityBps", "uint16"},
        {"physics", "PhysicsMetrics"},
        {"band", "uint8"},
        {"validatorId", "bytes32"},
        {"timestamp", "uint64"}}},
      {"EpisodeSubmission",
       {{"episodeHash", "bytes32"}, {"contributor", "address"}, {"taskId", "bytes32"}, {"capturedAt", "uint64"}}},
      {"DeviceBinding", {{"device", "address"}, {"contributor", "address"}, {"boundAt", "uint64"}}},
      {"LogCheckpoint", {{"treeSize", "uint64"}, {"rootHash", "bytes32"}, {"timestamp", "uint64"}}},
  };
  return defs;
}

json fields_json(const std::string& name) {
  json out = json::array();
  for (const auto& [n, t] : definitions().at(name)) out.push_back({{"name", n}, {"type", t}});
  return out;
}

json build_types(const std::string& primary) {
  json types = {{"EIP712Domain", fields_json("EIP712Domain")}, {primary, fields_json(primary)}};
  if (primary == "MotionAttestation") types["PhysicsMetrics"] = fields_json("PhysicsMetrics");
  return types;
}

}  // namespace

const json& oracle_types_json(const std::string& primary) {
  static const std::map<std::string, json> all = [] {
    std::map<std::string, json> m;
    for (const char* p : {"MotionAttestation", "EpisodeSubmission", "DeviceBinding", "LogCheckpoint"})
      m.emplace(p, build_types(p));
    return m;
  }();
  return all.at(primary);
}

const Bytes32& oracle_type_hash(const std::string& name) {
  static const std::map<std::string, Bytes32> hashes = [] {
    std::map<std::string, Bytes32> m;
    json all = build_types("MotionAttestation");
    for (const char* p : {"EpisodeSubmission", "DeviceBinding", "LogCheckpoint"}) all[p] = fields_json(p);
    for (const auto& [n, _] : definitions()) m.emplace(n, keccak256(std::string_view(*encode_type(all, n))));
    return m;
  }();
  return hashes.at(name);
}

}  // namespace han::eip712::detail
