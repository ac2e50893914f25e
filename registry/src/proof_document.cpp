#include "han/registry/proof_document.h"

#include <nlohmann/json.hpp>

#include "han/eip712/json_strict.h"
#include "han/eip712/oracle_types.h"

namespace han::registry {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxProofHashes = 128;  // two 64-level paths: more than any tree can need

Error bad(const std::string& field, const std::string& detail) {
  return make_error("invalid_proof_document", detail, field);
}

// A size or index must be a JSON integer ≥ 0: 1.5 or -1 must not be truncated or wrapped into another index.
Result<std::uint64_t> count_at(const json& doc, const char* key) {
  if (!doc.contains(key)) return bad(key, "missing");
  const json& v = doc[key];
  if (!v.is_number_unsigned()) return bad(key, "expected a non-negative integer");
  return v.get<std::uint64_t>();
}

Result<Bytes32> hash_at(const json& v, const std::string& field) {
  if (!v.is_string()) return bad(field, "expected a 0x-hex hash");
  auto h = Bytes32::from_hex(v.get_ref<const std::string&>());
  if (!h) return bad(field, "expected 32 bytes of 0x-hex");
  return h;
}

Result<std::vector<Bytes>> proof_at(const json& doc) {
  if (!doc.contains("proof") || !doc["proof"].is_array()) return bad("proof", "expected an array of hashes");
  const json& list = doc["proof"];
  if (list.size() > kMaxProofHashes) return bad("proof", "too many hashes");
  std::vector<Bytes> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto h = hash_at(list[i], "proof[" + std::to_string(i) + "]");
    if (!h) return h.error();
    out.emplace_back(h->bytes.begin(), h->bytes.end());
  }
  return out;
}

Result<ProofDocument> inclusion(const json& doc) {
  auto index = count_at(doc, "leaf_index");
  auto size = count_at(doc, "tree_size");
  if (!index) return index.error();
  if (!size) return size.error();
  auto leaf = hash_at(doc.contains("leaf_hash") ? doc["leaf_hash"] : json(), "leaf_hash");
  if (!leaf) return leaf.error();
  auto proof = proof_at(doc);
  if (!proof) return proof.error();
  return ProofDocument{InclusionProofDocument{*index, *size, *leaf, std::move(*proof)}};
}

Result<ProofDocument> consistency(const json& doc) {
  auto size1 = count_at(doc, "size1");
  auto size2 = count_at(doc, "size2");
  if (!size1) return size1.error();
  if (!size2) return size2.error();
  auto proof = proof_at(doc);
  if (!proof) return proof.error();
  return ProofDocument{ConsistencyProofDocument{*size1, *size2, std::move(*proof)}};
}

}  // namespace

Result<ProofDocument> parse_proof_document(std::string_view text) {
  auto doc = eip712::parse_json_strict(text);
  if (!doc) return doc.error();
  if (!doc->is_object() || !doc->contains("type") || !(*doc)["type"].is_string())
    return bad("type", "expected \"inclusion\" or \"consistency\"");
  const std::string& type = (*doc)["type"].get_ref<const std::string&>();
  if (type == "inclusion") return inclusion(*doc);
  if (type == "consistency") return consistency(*doc);
  return bad("type", "expected \"inclusion\" or \"consistency\"");
}

namespace {

struct SignedCheckpoint {
  eip712::LogCheckpoint checkpoint;
  Bytes32 digest;
  std::vector<Signature> signatures;
};

// {"typedData", "signatures": [...]} as the gateway serves it, or one "signature" (single-key gateways).
Result<std::vector<Signature>> signatures_of(const json& doc) {
  std::vector<Signature> out;
  if (doc.contains("signatures") && doc["signatures"].is_array()) {
    for (std::size_t i = 0; i < doc["signatures"].size(); ++i) {
      const json& s = doc["signatures"][i];
      auto sig = Signature::from_hex(s.is_string() ? s.get<std::string>() : std::string());
      if (!sig) return make_error("invalid_checkpoint", "malformed signature", "signatures[" + std::to_string(i) + "]");
      out.push_back(*sig);
    }
  } else if (doc.contains("signature") && doc["signature"].is_string()) {
    auto sig = Signature::from_hex(doc["signature"].get<std::string>());
    if (!sig) return make_error("invalid_checkpoint", "malformed signature", "signature");
    out.push_back(*sig);
  }
  if (out.empty()) return make_error("invalid_checkpoint", "expected {\"typedData\", \"signatures\": [...]}", "signatures");
  return out;
}

// The domain is the caller's, never the document's: a checkpoint the same key signed for another deployment
// (another chainId, verifyingContract, name or version) is refused with domain_mismatch.
Result<SignedCheckpoint> parse_signed_checkpoint(std::string_view text, const eip712::Domain& expected) {
  auto doc = eip712::parse_json_strict(text);
  if (!doc) return doc.error();
  if (!doc->is_object() || !doc->contains("typedData"))
    return make_error("invalid_checkpoint", "expected {\"typedData\", \"signatures\"}", "");
  const json& typed = (*doc)["typedData"];
  if (!typed.is_object()) return make_error("invalid_checkpoint", "typedData must be an object", "typedData");
  auto checkpoint = eip712::log_checkpoint_from_typed_data(typed, expected);
  if (!checkpoint) {
    Error e = checkpoint.error();
    e.field = "typedData." + e.field;
    return e;
  }
  auto sigs = signatures_of(*doc);
  if (!sigs) return sigs.error();
  return SignedCheckpoint{*checkpoint, eip712::digest(*checkpoint, expected), std::move(*sigs)};
}

}  // namespace

Result<TrustedRoot> verify_checkpoint_document(std::string_view text, const Address& signer,
                                               const eip712::Domain& expected) {
  auto cp = parse_signed_checkpoint(text, expected);
  if (!cp) return cp.error();
  for (const auto& sig : cp->signatures) {
    auto recovered = recover_signer(cp->digest, sig);
    if (!recovered) return make_error("invalid_checkpoint", recovered.error().detail, "signature");
    if (*recovered == signer) return TrustedRoot{cp->checkpoint.tree_size, cp->checkpoint.root_hash};
  }
  return make_error("signer_mismatch", "checkpoint not signed by the trusted signer", "signature");
}

Result<TrustedRoot> verify_checkpoint_document(std::string_view text, const OracleSet& oracles,
                                               const eip712::Domain& expected) {
  auto cp = parse_signed_checkpoint(text, expected);
  if (!cp) return cp.error();
  if (auto q = require_quorum(cp->digest, cp->signatures, oracles); !q) return q.error();
  return TrustedRoot{cp->checkpoint.tree_size, cp->checkpoint.root_hash};
}

}  // namespace han::registry
