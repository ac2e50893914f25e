// Internal: SPEC §2 step 3 — the device signature over EpisodeSubmission, its binding to exactly this
// contributor, and the capture-time window. Codes: invalid_submission_signature (401), device_not_bound,
// device_contributor_mismatch, captured_in_future, capture_too_old (403). The leader looks bindings up in
// its registry; a co-signer in its registry plus the contributor-signed binding the leader forwards.
#pragma once

#include <functional>

#include "episode_request.h"
#include "han/registry/registry.h"

namespace han::gateway {

/// The contributor a device is bound to (none: not bound).
using BoundTo = std::function<Result<std::optional<Address>>(const Address& device)>;

/// The capture device's address when the submission's provenance holds.
Result<Address> check_provenance(const EpisodeRequest& r, const Bytes32& episode_hash, const eip712::Domain& domain,
                                 const BoundTo& bound_to, const EpisodeLimits& limits, std::uint64_t now);
/// The same against `reg`'s bindings and domain (the leader's check).
Result<Address> check_provenance(const EpisodeRequest& r, const Bytes32& episode_hash, const registry::Registry& reg,
                                 const EpisodeLimits& limits, std::uint64_t now);

}  // namespace han::gateway
