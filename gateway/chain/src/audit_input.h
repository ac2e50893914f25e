// Internal: what the auditor reconciles, however it was read: the log's leaves with the attestations they
// stand for, and the signed checkpoints. From a registry database file (audit_db.cpp) or from a running
// gateway over HTTP (audit_gateway.cpp); the checks in audit.cpp see only this.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "han/chain/audit.h"
#include "han/registry/records.h"

namespace han::chain {

struct AuditedEntry {
  Bytes32 digest;                                        ///< the leaf data as the log holds it
  std::optional<eip712::MotionAttestation> attestation;  ///< the stored fields it stands for (none: missing)
  bool unreadable = false;  ///< one was served but did not read (an `integrity` finding already says so)
  std::vector<Signature> signatures;
};

struct AuditInput {
  eip712::Domain domain;
  std::vector<AuditedEntry> entries;
  std::vector<registry::StoredCheckpoint> checkpoints;
  std::vector<Finding> findings;  ///< what reading it found already (integrity, bad documents, proofs)
};

using Progress = std::function<void(std::uint64_t done, std::uint64_t total)>;

Result<AuditInput> read_audit_db(const std::string& path, const Progress& progress);
Result<AuditInput> read_audit_gateway(const std::string& url, const Progress& progress);

}  // namespace han::chain
