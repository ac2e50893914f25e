// Strict RFC 9162 §2.1.3.2 / §2.1.4.2 verifiers, in the chain form of transparency-dev/merkle.
#include <bit>

#include "han/registry/merkle.h"

namespace han::registry::merkle {

namespace {

Result<Bytes32> as_hash(ByteView b, const char* field) {
  if (b.size() != 32) return make_error("invalid_hash_length", "hash must be 32 bytes", field);
  return Bytes32::from_span(b);
}

Result<std::vector<Bytes32>> as_hashes(const std::vector<Bytes>& proof) {
  std::vector<Bytes32> out;
  out.reserve(proof.size());
  for (const auto& p : proof) {
    auto h = as_hash(p, "proof");
    if (!h) return h.error();
    out.push_back(*h);
  }
  return out;
}

// Number of proof nodes below the point where the leaf's path leaves the right border (inner) and on the
// border (border), for leaf `index` of a tree of `size` leaves.
struct Decomposition {
  unsigned inner;
  unsigned border;
};
Decomposition decompose(std::uint64_t index, std::uint64_t size) {
  const unsigned inner = static_cast<unsigned>(std::bit_width(index ^ (size - 1)));
  const unsigned border = static_cast<unsigned>(std::popcount(index >> inner));
  return {inner, border};
}

using It = std::vector<Bytes32>::const_iterator;

Bytes32 chain_inner(Bytes32 seed, It begin, It end, std::uint64_t index) {
  for (unsigned i = 0; begin != end; ++begin, ++i) {
    seed = ((index >> i) & 1) == 0 ? node_hash(seed, *begin) : node_hash(*begin, seed);
  }
  return seed;
}

Bytes32 chain_inner_right(Bytes32 seed, It begin, It end, std::uint64_t index) {
  for (unsigned i = 0; begin != end; ++begin, ++i) {
    if (((index >> i) & 1) == 1) seed = node_hash(*begin, seed);
  }
  return seed;
}

Bytes32 chain_border_right(Bytes32 seed, It begin, It end) {
  for (; begin != end; ++begin) seed = node_hash(*begin, seed);
  return seed;
}

}  // namespace

Result<Bytes32> root_from_inclusion_proof(std::uint64_t index, std::uint64_t size, ByteView leaf,
                                          const std::vector<Bytes>& proof_bytes) {
  if (index >= size) return make_error("index_out_of_range", "leaf index must be below the tree size", "index");
  auto seed = as_hash(leaf, "leaf_hash");
  if (!seed) return seed.error();
  auto proof = as_hashes(proof_bytes);
  if (!proof) return proof.error();
  const auto [inner, border] = decompose(index, size);
  if (proof->size() != inner + border) return make_error("wrong_proof_size", "inclusion proof has the wrong length", "proof");
  const It split = proof->begin() + inner;
  const Bytes32 r = chain_inner(*seed, proof->begin(), split, index);
  return chain_border_right(r, split, proof->end());
}

Status verify_inclusion(std::uint64_t index, std::uint64_t size, ByteView leaf, const std::vector<Bytes>& proof,
                        ByteView root_bytes) {
  auto expected = as_hash(root_bytes, "root");
  if (!expected) return expected.error();
  auto got = root_from_inclusion_proof(index, size, leaf, proof);
  if (!got) return got.error();
  if (*got != *expected) return make_error("root_mismatch", "inclusion proof does not lead to the root", "root");
  return ok_status();
}

Status verify_consistency(std::uint64_t size1, std::uint64_t size2, const std::vector<Bytes>& proof_bytes,
                          ByteView root1_bytes, ByteView root2_bytes) {
  auto root1 = as_hash(root1_bytes, "root1");
  if (!root1) return root1.error();
  auto root2 = as_hash(root2_bytes, "root2");
  if (!root2) return root2.error();
  auto proof = as_hashes(proof_bytes);
  if (!proof) return proof.error();
  if (size2 < size1) return make_error("invalid_sizes", "size2 is smaller than size1", "size2");
  if (size1 == 0) return make_error("invalid_sizes", "consistency from an empty tree is not defined", "size1");
  if (size1 == size2) {
    if (!proof->empty()) return make_error("wrong_proof_size", "equal sizes need an empty proof", "proof");
    if (*root1 != *root2) return make_error("root_mismatch", "equal sizes with different roots", "root2");
    return ok_status();
  }
  if (proof->empty()) return make_error("wrong_proof_size", "consistency proof is empty", "proof");

  auto [inner, border] = decompose(size1 - 1, size2);
  const unsigned shift = static_cast<unsigned>(std::countr_zero(size1));
  inner -= shift;
  // When size1 is a power of two its root is a node of the larger tree and is not repeated in the proof.
  const bool size1_is_subtree = size1 == (std::uint64_t{1} << shift);
  const Bytes32 seed = size1_is_subtree ? *root1 : proof->front();
  const std::size_t start = size1_is_subtree ? 0 : 1;
  if (proof->size() != start + inner + border) {
    return make_error("wrong_proof_size", "consistency proof has the wrong length", "proof");
  }
  const It begin = proof->begin() + static_cast<std::ptrdiff_t>(start);
  const It split = begin + inner;
  const std::uint64_t mask = (size1 - 1) >> shift;

  const Bytes32 hash1 = chain_border_right(chain_inner_right(seed, begin, split, mask), split, proof->end());
  if (hash1 != *root1) return make_error("root_mismatch", "proof does not lead to root1", "root1");
  const Bytes32 hash2 = chain_border_right(chain_inner(seed, begin, split, mask), split, proof->end());
  if (hash2 != *root2) return make_error("root_mismatch", "proof does not lead to root2", "root2");
  return ok_status();
}

}  // namespace han::registry::merkle
