// m of n oracle signatures (SPEC §3.3): who signed a digest, and whether at least m distinct registered
// oracles did. One check for every verifier: the leader filtering its co-signers' answers, `hanctl verify`,
// `hanctl log verify --checkpoint` and the auditor. Pure functions, no database.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "han/eip712/secp256k1.h"

namespace han::registry {

struct OracleSet {
  std::vector<Address> members;  ///< the registered oracle addresses
  std::size_t quorum = 1;        ///< m: distinct member signatures required
};

/// Why a signature does or does not count (stable names: ok, bad_signature, signer_not_oracle,
/// duplicate_signer — the auditor's finding kinds).
enum class SignerStatus { ok, bad_signature, not_oracle, duplicate };
std::string_view signer_status_name(SignerStatus s);

struct SignerCheck {
  SignerStatus status = SignerStatus::bad_signature;
  std::optional<Address> signer;  ///< the recovered address (none for bad_signature)
  std::string detail;             ///< why it does not count (empty when ok)
};

struct QuorumCheck {
  std::vector<SignerCheck> each;  ///< one per signature, in order
  std::vector<Address> signers;   ///< distinct oracle signers, in order of first signature
  std::size_t quorum = 1;
  bool met() const { return signers.size() >= quorum; }
};

/// Checks every signature over `digest` (low s, v ∈ {27, 28}, recovers to a member, not repeated).
QuorumCheck check_quorum(const Bytes32& digest, const std::vector<Signature>& signatures, const OracleSet& set);

/// Ok only when every signature counts and at least m distinct members signed. Errors: `quorum_not_met`
/// (field "signatures"), or the first refused signature's status name (field "signatures[i]").
Status require_quorum(const Bytes32& digest, const std::vector<Signature>& signatures, const OracleSet& set);

/// `set` holds together: members distinct and non-zero, 1 ≤ quorum ≤ members (`invalid_oracle_set`).
Status check_oracle_set(const OracleSet& set);

}  // namespace han::registry
