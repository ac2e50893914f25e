// Internal: episode, attestation and eligibility rows.
#pragma once

#include <optional>

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::episodes {

/// The attestation columns of table `attestations a`, in the order attestation_row() reads them (0..15).
inline constexpr const char* kAttestationFields =
    "a.episode_hash, a.contributor, a.task_id, a.quality_bps, a.survived, a.tracked_ms, a.mpjpe_um, "
    "a.foot_skate_um_s, a.residual_bps, a.assist_bps, a.band, a.validator_id, a.timestamp, a.digest, a.signatures, "
    "a.log_index";
StoredAttestation attestation_row(const sql::Stmt& st);

std::optional<StoredAttestation> find(sql::Db& db, const Bytes32& episode_hash);
std::optional<StoredAttestation> at_index(sql::Db& db, std::uint64_t log_index);
/// Inserts an episodes row; returns its id.
std::int64_t insert_episode(sql::Db& db, const Bytes32& episode_hash, const Address& contributor,
                            const EpisodeMeta& meta, const std::optional<GateMetrics>& metrics, double quality,
                            std::optional<double> novelty, std::uint8_t band, const std::vector<std::string>& reasons,
                            bool accepted, std::uint64_t recorded_at);

/// Whether a rejection of `episode_hash` by `validator_id` is recorded already.
bool rejection_exists(sql::Db& db, const Bytes32& episode_hash, const Bytes32& validator_id);
void set_validator_id(sql::Db& db, std::int64_t episode_id, const Bytes32& validator_id);

}  // namespace han::registry::episodes
