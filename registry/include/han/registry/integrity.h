// The database integrity checker behind `hanctl db check` and the crash test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "han/eip712/bytes.h"

namespace han::registry {

/// An append the writer acknowledged after its commit: leaf `log_index` holds `episode_hash`'s attestation.
struct AckedAppend {
  std::uint64_t log_index = 0;
  Bytes32 episode_hash;
};

struct IntegrityReport {
  std::uint64_t log_size = 0;
  std::vector<std::string> failures;  ///< empty when every check passed
  bool ok() const { return failures.empty(); }
};

/// Checks: PRAGMA integrity_check and foreign_key_check; every stored tree node against a recomputation
/// from the leaves; the root and every checkpoint root recomputed from leaves alone; attestation digests
/// and signing records; one attestation, leaf and eligibility record per accepted episode; every acked
/// append present exactly once; ledger invariants re-derived from history (veHAN state, pools = HAN
/// spent, capacity used ≤ available). Opens the file read-only.
Result<IntegrityReport> check_integrity(const std::string& path, const std::vector<AckedAppend>& acked = {});

}  // namespace han::registry
