// Internal: the SPEC §3 type definitions as eth_signTypedData_v4 `types` objects, and their type hashes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::eip712::detail {

/// The full `types` object (EIP712Domain, the primary type and what it references) for one SPEC §3 type.
/// Precondition: primary is MotionAttestation, EpisodeSubmission, DeviceBinding or LogCheckpoint.
const nlohmann::json& oracle_types_json(const std::string& primary);

/// keccak256(encodeType(name)) for EIP712Domain, PhysicsMetrics and the four SPEC §3 primary types.
const Bytes32& oracle_type_hash(const std::string& name);

}  // namespace han::eip712::detail
