// Internal: episode, attestation and eligibility rows.
#pragma once

#include <optional>

#include "han/registry/records.h"
#include "sqlite.h"

namespace han::registry::episodes {

std::optional<StoredAttestation> find(sql::Db& db, const Bytes32& episode_hash);
std::optional<StoredAttestation> at_index(sql::Db& db, std::uint64_t log_index);
/// Inserts an episodes row; returns its id.
std::int64_t insert_episode(sql::Db& db, const Bytes32& episode_hash, const Address& contributor,
                            const EpisodeMeta& meta, const std::optional<GateMetrics>& metrics, double quality,
                            std::optional<double> novelty, std::uint8_t band, const std::vector<std::string>& reasons,
                            bool accepted, std::uint64_t recorded_at);

}  // namespace han::registry::episodes
