// RFC 9162 §2.1 tree hashing and proof construction (MTH, PATH, SUBPROOF) over a perfect-subtree source.
#include <bit>

#include "han/eip712/hash.h"
#include "han/registry/merkle.h"

namespace han::registry::merkle {

Bytes32 leaf_hash(ByteView data) {
  Bytes buf;
  buf.reserve(data.size() + 1);
  buf.push_back(0x00);
  append(buf, data);
  return sha256(buf);
}

Bytes32 node_hash(const Bytes32& left, const Bytes32& right) {
  std::uint8_t buf[65];
  buf[0] = 0x01;
  std::copy(left.bytes.begin(), left.bytes.end(), buf + 1);
  std::copy(right.bytes.begin(), right.bytes.end(), buf + 33);
  return sha256(ByteView(buf, sizeof buf));
}

Bytes32 empty_root() { return sha256(ByteView()); }

namespace {
// The largest power of two strictly less than n (n ≥ 2): the RFC split point k.
std::uint64_t split_point(std::uint64_t n) { return std::bit_floor(n - 1); }
}  // namespace

// Ranges reached by the RFC recursion start at a multiple of their enclosing power of two, so every
// left part is a perfect subtree (one read) and only the right spine recurses.
Bytes32 range_hash(std::uint64_t begin, std::uint64_t end, const NodeSource& nodes) {
  const std::uint64_t n = end - begin;
  if (std::has_single_bit(n)) {
    const unsigned level = static_cast<unsigned>(std::countr_zero(n));
    return nodes(level, begin >> level);
  }
  const std::uint64_t k = split_point(n);
  return node_hash(range_hash(begin, begin + k, nodes), range_hash(begin + k, end, nodes));
}

Bytes32 root(std::uint64_t size, const NodeSource& nodes) {
  return size == 0 ? empty_root() : range_hash(0, size, nodes);
}

namespace {
void path(std::uint64_t m, std::uint64_t begin, std::uint64_t end, const NodeSource& nodes,
          std::vector<Bytes32>& out) {
  const std::uint64_t n = end - begin;
  if (n == 1) return;
  const std::uint64_t k = split_point(n);
  if (m < k) {
    path(m, begin, begin + k, nodes, out);
    out.push_back(range_hash(begin + k, end, nodes));
  } else {
    path(m - k, begin + k, end, nodes, out);
    out.push_back(range_hash(begin, begin + k, nodes));
  }
}

void subproof(std::uint64_t m, std::uint64_t begin, std::uint64_t end, bool whole, const NodeSource& nodes,
              std::vector<Bytes32>& out) {
  const std::uint64_t n = end - begin;
  if (m == n) {
    if (!whole) out.push_back(range_hash(begin, end, nodes));
    return;
  }
  const std::uint64_t k = split_point(n);
  if (m <= k) {
    subproof(m, begin, begin + k, whole, nodes, out);
    out.push_back(range_hash(begin + k, end, nodes));
  } else {
    subproof(m - k, begin + k, end, false, nodes, out);
    out.push_back(range_hash(begin, begin + k, nodes));
  }
}
}  // namespace

std::vector<Bytes32> inclusion_proof(std::uint64_t index, std::uint64_t size, const NodeSource& nodes) {
  std::vector<Bytes32> out;
  path(index, 0, size, nodes, out);
  return out;
}

std::vector<Bytes32> consistency_proof(std::uint64_t m, std::uint64_t n, const NodeSource& nodes) {
  std::vector<Bytes32> out;
  subproof(m, 0, n, true, nodes, out);
  return out;
}

void RootAccumulator::push(const Bytes32& leaf) {
  stack_.push_back(leaf);
  // Each trailing 1 bit of the old size is a perfect subtree of equal size to merge with.
  for (std::uint64_t s = size_; s & 1; s >>= 1) {
    const Bytes32 right = stack_.back();
    stack_.pop_back();
    stack_.back() = node_hash(stack_.back(), right);
  }
  ++size_;
}

Bytes32 RootAccumulator::root() const {
  if (stack_.empty()) return empty_root();
  Bytes32 acc = stack_.back();
  for (auto it = stack_.rbegin() + 1; it != stack_.rend(); ++it) acc = node_hash(*it, acc);
  return acc;
}

std::vector<Bytes> to_bytes(const std::vector<Bytes32>& proof) {
  std::vector<Bytes> out;
  out.reserve(proof.size());
  for (const auto& h : proof) out.emplace_back(h.bytes.begin(), h.bytes.end());
  return out;
}

}  // namespace han::registry::merkle
