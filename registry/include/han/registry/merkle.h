// RFC 6962 / RFC 9162 Merkle tree hashing, proof construction over any node source, and strict proof
// verification. Pure functions: no database needed (auditors and tests use these directly).
//
// Hashes: leaf = SHA-256(0x00 ‖ d), node = SHA-256(0x01 ‖ left ‖ right), empty tree = SHA-256("").
// Proofs are ordered leaf-to-root. Leaf indices are 0-based.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "han/eip712/bytes.h"

namespace han::registry::merkle {

Bytes32 leaf_hash(ByteView data);
Bytes32 node_hash(const Bytes32& left, const Bytes32& right);
Bytes32 empty_root();

/// Hash of the perfect subtree at (level, index): leaves [index·2^level, (index+1)·2^level).
/// Level 0 returns leaf hashes. The source must hold every complete subtree of the tree being read.
using NodeSource = std::function<Bytes32(unsigned level, std::uint64_t index)>;

/// MTH(D[begin:end]) of any RFC subtree range, from O(log n) perfect-subtree reads. Precondition: begin < end.
Bytes32 range_hash(std::uint64_t begin, std::uint64_t end, const NodeSource& nodes);
/// Root of the first `size` leaves (empty_root() for 0).
Bytes32 root(std::uint64_t size, const NodeSource& nodes);
/// PATH(index, D[0:size]). Precondition: index < size.
std::vector<Bytes32> inclusion_proof(std::uint64_t index, std::uint64_t size, const NodeSource& nodes);
/// PROOF(m, D[0:n]). Precondition: 0 < m ≤ n (m = n gives an empty proof).
std::vector<Bytes32> consistency_proof(std::uint64_t m, std::uint64_t n, const NodeSource& nodes);

/// Folds leaves into a root left to right with a stack of perfect subtrees (O(log n) memory); the
/// integrity checker uses it to recompute roots independently of the stored nodes.
class RootAccumulator {
 public:
  void push(const Bytes32& leaf_hash);
  std::uint64_t size() const { return size_; }
  Bytes32 root() const;

 private:
  std::vector<Bytes32> stack_;  // perfect subtrees, largest first
  std::uint64_t size_ = 0;
};

// Strict verification (the rules of transparency-dev/merkle plus): every hash must be exactly 32 bytes;
// consistency from size 0 is refused; m = n needs an empty proof and equal roots. Errors:
// invalid_hash_length, index_out_of_range, wrong_proof_size, root_mismatch, invalid_sizes.

/// The root implied by an inclusion proof.
Result<Bytes32> root_from_inclusion_proof(std::uint64_t index, std::uint64_t size, ByteView leaf_hash,
                                          const std::vector<Bytes>& proof);
Status verify_inclusion(std::uint64_t index, std::uint64_t size, ByteView leaf_hash, const std::vector<Bytes>& proof,
                        ByteView root);
Status verify_consistency(std::uint64_t size1, std::uint64_t size2, const std::vector<Bytes>& proof, ByteView root1,
                          ByteView root2);

/// Converts a produced proof to the byte form the verifiers take.
std::vector<Bytes> to_bytes(const std::vector<Bytes32>& proof);

}  // namespace han::registry::merkle
