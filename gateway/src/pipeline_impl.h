// Internal: the Pipeline's state, shared by pipeline.cpp (set-up and reads) and pipeline_submit.cpp.
#pragma once

#include <mutex>

#include "cosign_log.h"
#include "episode_locks.h"
#include "han/gateway/novelty.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"

namespace han::gateway {

struct Pipeline::Impl {
  PipelineDeps deps;
  NoveltyIndex novelty;
  mutable EpisodeLocks locks;
  std::unique_ptr<CosignLog> cosign_log;  ///< co-signer mode only
  mutable std::mutex cosign_checkpoint_mu;  ///< one checkpoint proposal at a time against cosign_log

  explicit Impl(PipelineDeps d);
  std::uint64_t now() const { return deps.clock(); }
  const eip712::Domain& domain() const { return deps.registry->config().domain; }
  /// The submit body for a stored attestation: its proof against the tree right after its leaf
  /// (size logIndex + 1), so a repeat answers byte for byte the same body.
  Result<nlohmann::json> stored_body(const registry::StoredAttestation& s) const;
};

/// An Error as its Answer (status from status_for).
/// A 503 (busy database, too few co-signers) says when to retry.
inline Answer answer_error(const Error& e) {
  Answer a = error_answer(status_for(e), e);
  if (a.status == 503) a.retry_after_s = 5;
  return a;
}

}  // namespace han::gateway
