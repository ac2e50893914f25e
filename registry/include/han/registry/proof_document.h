// The auditor's documents: a proof as `hanctl log prove` prints it, and a signed checkpoint as the gateway
// serves it. Both are read strictly (duplicate keys, non-integral or negative sizes, wrong hash lengths are
// errors naming the field) and carry no trust of their own: roots come from the caller or from a checkpoint
// whose signature recovers to a signer the caller trusts.
//
// Proof JSON: {"type":"inclusion","leaf_index":I,"tree_size":N,"leaf_hash":"0x…","proof":["0x…",…],
//              "root":"0x…"?} or {"type":"consistency","size1":M,"size2":N,"proof":[…],"root1"?,"root2"?}.
// Checkpoint JSON: {"typedData": <LogCheckpoint eth_signTypedData_v4 document>, "signatures": ["0x…", …]}
// (as the gateway serves it; a single "signature" is read too). Its domain must be the caller's `expected`
// one (the log's: the registry's recorded domain): the document's own domain vouches for nothing, since the
// same oracle key may sign for other deployments.
// Error codes: the json_strict.h and typed_data.h codes, invalid_proof_document, invalid_checkpoint,
// domain_mismatch (field typedData.domain.<name|version|chainId|verifyingContract>), signer_mismatch.
#pragma once

#include <cstdint>
#include <string_view>
#include <variant>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/secp256k1.h"
#include "han/registry/quorum.h"

namespace han::registry {

struct InclusionProofDocument {
  std::uint64_t leaf_index = 0;
  std::uint64_t tree_size = 0;
  Bytes32 leaf_hash;
  std::vector<Bytes> proof;
};

struct ConsistencyProofDocument {
  std::uint64_t size1 = 0;
  std::uint64_t size2 = 0;
  std::vector<Bytes> proof;
};

using ProofDocument = std::variant<InclusionProofDocument, ConsistencyProofDocument>;

/// Parses a proof document. Its own roots, if present, are ignored: they prove nothing.
Result<ProofDocument> parse_proof_document(std::string_view text);

struct TrustedRoot {
  std::uint64_t tree_size = 0;
  Bytes32 root;
};

/// Reads a signed LogCheckpoint document and returns its (tree size, root) only when its domain is `expected`
/// (`domain_mismatch` otherwise) and one of its signatures recovers to `signer` (`signer_mismatch` otherwise).
Result<TrustedRoot> verify_checkpoint_document(std::string_view text, const Address& signer,
                                               const eip712::Domain& expected);
/// The same for a quorum: every signature valid and from `oracles`, at least m distinct (require_quorum's
/// errors: quorum_not_met, signer_not_oracle, duplicate_signer, bad_signature).
Result<TrustedRoot> verify_checkpoint_document(std::string_view text, const OracleSet& oracles,
                                               const eip712::Domain& expected);

}  // namespace han::registry
