// The auditor behind `hanctl audit` (SPEC §7, issue 8): reconciles a registry database with the oracle set
// and the chain. On top of the registry's integrity check (every digest recomputed from its fields, every
// root recomputed from the leaves, leaves and attestations one to one), it checks that every attestation
// and checkpoint carries at least `quorum` distinct signers of the oracle set and nothing else, that the
// log still extends the last checkpoint this auditor verified (kept in a state file, as CT monitors do),
// and that every on-chain anchor equals the log's checkpoint at its tree size.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "han/chain/rpc_client.h"

namespace han::chain {

/// A checkpoint the auditor verified before (the --state file).
struct TrustedCheckpoint {
  std::uint64_t tree_size = 0;
  Bytes32 root_hash;
};

struct AuditOptions {
  std::string db_path;           ///< a registry database file, or
  std::string gateway_url;       ///< a running gateway (http://HOST:PORT): entries and checkpoints over HTTP
  std::vector<Address> oracles;  ///< empty: read from ProofRegistry (needs rpc)
  std::size_t quorum = 0;        ///< 0: read from ProofRegistry
  RpcClient* rpc = nullptr;      ///< with proof_registry: compare with the on-chain anchors
  std::optional<Address> proof_registry;
  std::optional<TrustedCheckpoint> last_verified;
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
};

/// One discrepancy: `kind` is stable (integrity, signer_not_oracle, duplicate_signer, quorum_not_met,
/// bad_signature, entry_altered, fork, log_shrunk, anchor_mismatch, anchor_without_checkpoint), `where` names the entry,
/// checkpoint or anchor, `detail` says what differs.
struct Finding {
  std::string kind;
  std::string where;
  std::string detail;
};

struct AuditReport {
  std::uint64_t entries = 0;
  std::uint64_t checkpoints = 0;
  std::uint64_t anchors = 0;
  std::uint64_t unanchored_checkpoints = 0;  ///< normal between daily anchors; not a finding
  std::vector<Finding> findings;
  std::optional<TrustedCheckpoint> newest_verified;  ///< set only when there are no findings
  bool ok() const { return findings.empty(); }
};

/// Errors only when the audit cannot run (unreadable database, unreachable node, no oracle set);
/// every discrepancy is a Finding.
Result<AuditReport> audit(const AuditOptions& options);

}  // namespace han::chain
