#include "han/gateway/log_json.h"

namespace han::gateway {

namespace {
using nlohmann::json;

json hashes(const std::vector<Bytes32>& v) {
  json out = json::array();
  for (const auto& h : v) out.push_back(h.hex());
  return out;
}

json signatures_json(const std::vector<Signature>& sigs) {
  json out = json::array();
  for (const auto& s : sigs) out.push_back(s.hex());
  return out;
}
}  // namespace

json inclusion_proof_json(const registry::InclusionProof& p, const Bytes32& root) {
  return {{"type", "inclusion"}, {"leaf_index", p.index}, {"tree_size", p.tree_size}, {"leaf_hash", p.leaf_hash.hex()},
          {"root", root.hex()},  {"proof", hashes(p.proof)}};
}

json consistency_proof_json(std::uint64_t from, std::uint64_t to, const Bytes32& root1, const Bytes32& root2,
                            const std::vector<Bytes32>& proof) {
  return {{"type", "consistency"}, {"size1", from}, {"size2", to}, {"root1", root1.hex()}, {"root2", root2.hex()},
          {"proof", hashes(proof)}};
}

json checkpoint_json(const registry::StoredCheckpoint& c, const eip712::Domain& domain) {
  return {{"typedData", eip712::to_typed_data(c.checkpoint, domain)},
          {"signatures", signatures_json(c.signatures)},
          {"digest", c.digest.hex()},
          {"treeSize", c.checkpoint.tree_size},
          {"rootHash", c.checkpoint.root_hash.hex()}};
}


json attestation_entry_json(const registry::StoredAttestation& s, const eip712::Domain& domain) {
  return {{"typedData", eip712::to_typed_data(s.attestation, domain)}, {"signatures", signatures_json(s.signatures)}};
}

json attestation_json(const registry::StoredAttestation& s, const eip712::Domain& domain, const json& inclusion_proof) {
  return {{"typedData", eip712::to_typed_data(s.attestation, domain)},
          {"signatures", signatures_json(s.signatures)},
          {"digest", s.digest.hex()},
          {"logIndex", s.log_index},
          {"inclusionProof", inclusion_proof},
          {"band", s.attestation.band},
          {"metrics", physics_json(s.attestation.physics)}};
}

}  // namespace han::gateway
