// Internal: SPEC §2 step 3 — the device signature over EpisodeSubmission, its binding to exactly this
// contributor, and the capture-time window. Codes: invalid_submission_signature (401), device_not_bound,
// device_contributor_mismatch, captured_in_future, capture_too_old (403).
#pragma once

#include "episode_request.h"
#include "han/registry/registry.h"

namespace han::gateway {

/// The capture device's address when the submission's provenance holds.
Result<Address> check_provenance(const EpisodeRequest& r, const Bytes32& episode_hash, const registry::Registry& reg,
                                 const EpisodeLimits& limits, std::uint64_t now);

}  // namespace han::gateway
