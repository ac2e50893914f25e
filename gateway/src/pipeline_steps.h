// Internal: the steps of SPEC §2 that a leader and a co-signer share (parse, hash, gate, quality, the
// attestation they imply), so that both build an attestation from one piece of code.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episode_request.h"
#include "han/eip712/oracle_types.h"
#include "pipeline_impl.h"

namespace han::gateway {

// Everything steps 4–7 work out before anything is recorded.
struct Assessed {
  EpisodeRequest request;
  Bytes32 episode_hash;
  Address device;
  std::optional<double> novelty;
  validator::GateResult gate;
  eip712::PhysicsMetrics physics;
  registry::GateMetrics metrics;  ///< the gate run's numbers the record keeps (a retry: the reserved run's)
  registry::WeightFactors weight;  ///< Eq. 1's factors the record keeps (a retry: the reserved run's)
  double quality = 0;
  std::vector<std::string> flags;
};

namespace submit_steps {

RequestLimits request_limits(const Pipeline::Impl& p);
/// Steps 1–2: the request parsed and bounded, its episodeHash recomputed (a differing claimed hash fails).
Result<Assessed> parse_and_hash(const Pipeline::Impl& p, const nlohmann::json& body);
/// Steps 5–6 with `a.novelty` already set: the gate's numbers, the band and Q.
Status gate_and_quality(const Pipeline::Impl& p, Assessed& a);
/// The MotionAttestation steps 1–7 imply, signed at `timestamp`.
eip712::MotionAttestation attestation_of(const Assessed& a, std::uint64_t timestamp);

}  // namespace submit_steps

}  // namespace han::gateway
