// The JSON the gateway answers with for log objects: attestation bodies, checkpoints, and proofs in the
// shape of `hanctl log prove` ({type, leaf_index, tree_size, leaf_hash, root, proof} / {type, size1,
// size2, root1, root2, proof}).
#pragma once

#include <nlohmann/json.hpp>

#include "han/registry/registry.h"

namespace han::gateway {

nlohmann::json inclusion_proof_json(const registry::InclusionProof& p, const Bytes32& root);
nlohmann::json consistency_proof_json(std::uint64_t from, std::uint64_t to, const Bytes32& root1, const Bytes32& root2,
                                      const std::vector<Bytes32>& proof);
/// {typedData, signatures, digest, treeSize, rootHash}
nlohmann::json checkpoint_json(const registry::StoredCheckpoint& c, const eip712::Domain& domain);
/// {typedData, signatures}: a log entry's attestation (GET /v1/log/entries?attestations=true)
nlohmann::json attestation_entry_json(const registry::StoredAttestation& s, const eip712::Domain& domain);
/// {typedData, signatures, digest, logIndex, inclusionProof, band, metrics}
nlohmann::json attestation_json(const registry::StoredAttestation& s, const eip712::Domain& domain,
                                const nlohmann::json& inclusion_proof);

}  // namespace han::gateway
