// libFuzzer target: the auditor's proof and checkpoint documents (registry/proof_document.h) and the
// strict verifiers behind `hanctl log verify`. Invariants: no crash or sanitizer report; a proof that
// verifies against the fixed trusted root is one the tree really has (checked against a recomputed root).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "han/registry/merkle.h"
#include "han/registry/proof_document.h"

namespace merkle = han::registry::merkle;

namespace {

// Trees of leaves H(i); consistency proofs against the 7-leaf one: small enough to recompute, odd-sized so that every proof shape occurs.
constexpr std::uint64_t kSize = 7;
// Inclusion proofs are checked against the recomputed tree of their claimed size, up to this many leaves.
constexpr std::uint64_t kMaxCheckedSize = 64;

han::Bytes32 leaf(std::uint64_t i) {
  const std::uint8_t b = static_cast<std::uint8_t>(i);
  return merkle::leaf_hash(han::ByteView(&b, 1));
}

han::Bytes32 root_of(std::uint64_t n) {
  merkle::RootAccumulator acc;
  for (std::uint64_t i = 0; i < n; ++i) acc.push(leaf(i));
  return acc.root();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const han::Address kSigner = han::Address::parse("0x00000000000000000000000000000000000000aa").value();
  // The corpus checkpoints' domain: the defaults with this contract, so that a mutated domain meets domain_mismatch.
  static const han::eip712::Domain kDomain{"Humanoid Network Oracle", "1", 84532, kSigner};
  (void)han::registry::verify_checkpoint_document(text, kSigner, kDomain);
  auto doc = han::registry::parse_proof_document(text);
  if (!doc) return 0;
  if (const auto* p = std::get_if<han::registry::InclusionProofDocument>(&*doc)) {
    // A verifier takes the trusted root *for the claimed size* (`hanctl log verify` looks it up by
    // tree_size): RFC 6962 binds (index, size) to a proof only through the path's shape, so a size-7 proof
    // also verifies as a size-8 one against the size-7 root (finding_size_shares_the_path_shape). The
    // soundness property: a proof that verifies against the real root of its claimed size names a leaf
    // that tree really has.
    if (p->tree_size == 0 || p->tree_size > kMaxCheckedSize) return 0;
    const han::Bytes32 root = root_of(p->tree_size);
    const bool ok = merkle::verify_inclusion(p->leaf_index, p->tree_size, p->leaf_hash.view(), p->proof, root.view()).ok();
    if (ok && (p->leaf_index >= p->tree_size || p->leaf_hash != leaf(p->leaf_index))) __builtin_trap();
  } else {
    const auto& c = std::get<han::registry::ConsistencyProofDocument>(*doc);
    if (c.size1 == 0 || c.size1 > kSize) return 0;
    static const han::Bytes32 r2 = root_of(kSize);
    const han::Bytes32 r1 = root_of(c.size1);
    (void)merkle::verify_consistency(c.size1, c.size2, c.proof, r1.view(), r2.view());
  }
  return 0;
}
