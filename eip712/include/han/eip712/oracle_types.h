// The SPEC §3 typed-data structs of the Humanoid Network oracle, with exact rounding rules.
//
// Each struct converts to and from an eth_signTypedData_v4 document under a Domain; digest() is the
// EIP-712 digest that gets signed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/uint256.h"

namespace han::eip712 {

/// EIP712Domain(string name,string version,uint256 chainId,address verifyingContract).
struct Domain {
  std::string name = "Humanoid Network Oracle";
  std::string version = "1";
  uint256 chain_id = 84532;  // Base Sepolia
  Address verifying_contract;
};

/// PhysicsMetrics(bool survived,uint32 trackedMs,uint32 mpjpeMicrometers,
///                uint32 footSkateMicrometersPerSecond,uint16 residualBps,uint16 assistBps)
struct PhysicsMetrics {
  bool survived = false;
  std::uint32_t tracked_ms = 0;
  std::uint32_t mpjpe_micrometers = 0;
  std::uint32_t foot_skate_micrometers_per_second = 0;
  std::uint16_t residual_bps = 0;
  std::uint16_t assist_bps = 0;

  /// From gate outputs, with SPEC §3 rounding (half away from zero; every value clamped into its type, so
  /// bps cap at 65535 and negatives or NaN give 0):
  /// trackedMs = round(d·1000), mpjpe = round(μ_mm·1000), footSkate = round(φ_cm/s·10000),
  /// residualBps = round(10000·residual_fraction_of_mg), assistBps = round(10000·assist_fraction_of_mg).
  static PhysicsMetrics from_gate(bool survived, double tracked_s, double mpjpe_mm, double foot_skate_cm_s,
                                  double residual_g_mean, double assist_g_mean);
};

/// MotionAttestation(bytes32 episodeHash,address contributor,bytes32 taskId,uint16 qualityBps,
///                   PhysicsMetrics physics,uint8 band,bytes32 validatorId,uint64 timestamp)
struct MotionAttestation {
  Bytes32 episode_hash;
  Address contributor;
  Bytes32 task_id;                ///< keccak256(utf8(canonical task name)); see task_id()
  std::uint16_t quality_bps = 0;  ///< round(Q·10000); see quality_bps()
  PhysicsMetrics physics;
  std::uint8_t band = 0;
  Bytes32 validator_id;
  std::uint64_t timestamp = 0;
};

/// EpisodeSubmission(bytes32 episodeHash,address contributor,bytes32 taskId,uint64 capturedAt); device-signed.
struct EpisodeSubmission {
  Bytes32 episode_hash;
  Address contributor;
  Bytes32 task_id;
  std::uint64_t captured_at = 0;
};

/// DeviceBinding(address device,address contributor,uint64 boundAt); contributor-signed.
struct DeviceBinding {
  Address device;
  Address contributor;
  std::uint64_t bound_at = 0;
};

/// LogCheckpoint(uint64 treeSize,bytes32 rootHash,uint64 timestamp); oracle-signed.
struct LogCheckpoint {
  std::uint64_t tree_size = 0;
  Bytes32 root_hash;
  std::uint64_t timestamp = 0;
};

/// keccak256 of the UTF-8 task name.
Bytes32 task_id(std::string_view canonical_task_name);
/// round(Q·10000) half away from zero, Q clipped to [0, 1].
std::uint16_t quality_bps(double q);
/// Rounds half away from zero (SPEC §3).
double round_half_away(double x);

// Conversions. to_typed_data builds a full eth_signTypedData_v4 document (uint64 values as numbers when
// ≤ 2^53−1, else decimal strings); from_typed_data accepts one, checks primaryType (`invalid_typed_data`),
// types (`invalid_type`: exactly the SPEC §3 definitions; EIP712Domain may be left out), every value
// strictly (the codes of typed_data.h) and the domain (`domain_mismatch`), and fails naming the field.
/// The `physics` struct of a MotionAttestation message as JSON (the typed-data field names).
nlohmann::json physics_json(const PhysicsMetrics& p);
nlohmann::json to_typed_data(const MotionAttestation& a, const Domain& d);
nlohmann::json to_typed_data(const EpisodeSubmission& s, const Domain& d);
nlohmann::json to_typed_data(const DeviceBinding& b, const Domain& d);
nlohmann::json to_typed_data(const LogCheckpoint& c, const Domain& d);

Result<MotionAttestation> motion_attestation_from_typed_data(const nlohmann::json& doc, const Domain& expected);
Result<EpisodeSubmission> episode_submission_from_typed_data(const nlohmann::json& doc, const Domain& expected);
Result<DeviceBinding> device_binding_from_typed_data(const nlohmann::json& doc, const Domain& expected);
Result<LogCheckpoint> log_checkpoint_from_typed_data(const nlohmann::json& doc, const Domain& expected);

/// The domain as eth_signTypedData_v4 JSON (chainId a number when ≤ 2^53−1, else a decimal string).
nlohmann::json domain_json(const Domain& d);
/// hashStruct(EIP712Domain, d).
Bytes32 domain_separator(const Domain& d);

/// hashStruct(type, value), computed directly (no JSON); equal to the generic encoder's.
Bytes32 struct_hash(const MotionAttestation& a);
Bytes32 struct_hash(const EpisodeSubmission& s);
Bytes32 struct_hash(const DeviceBinding& b);
Bytes32 struct_hash(const LogCheckpoint& c);

/// EIP-712 digests (keccak256(0x1901 ‖ domainSeparator ‖ hashStruct(message))).
Bytes32 digest(const MotionAttestation& a, const Domain& d);
Bytes32 digest(const EpisodeSubmission& s, const Domain& d);
Bytes32 digest(const DeviceBinding& b, const Domain& d);
Bytes32 digest(const LogCheckpoint& c, const Domain& d);

}  // namespace han::eip712
