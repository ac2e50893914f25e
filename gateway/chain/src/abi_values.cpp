#include "abi_values.h"

#include <limits>

namespace han::chain::abiv {

abi::AbiValue signatures(const std::vector<Signature>& sigs) {
  std::vector<abi::AbiValue> items;
  for (const auto& s : sigs) items.push_back(abi::AbiValue::bytes(Bytes(s.bytes.begin(), s.bytes.end())));
  return abi::AbiValue::list(std::move(items));
}

bool get(const abi::AbiValue& v, uint256& out) {
  const auto* i = std::get_if<abi::Int>(&v.v);
  if (!i || *i < 0 || *i > abi::Int(std::numeric_limits<uint256>::max())) return false;
  out = static_cast<uint256>(*i);
  return true;
}

bool get(const abi::AbiValue& v, std::uint64_t& out) {
  uint256 wide;
  if (!get(v, wide) || wide > std::numeric_limits<std::uint64_t>::max()) return false;
  out = static_cast<std::uint64_t>(wide);
  return true;
}

bool get(const abi::AbiValue& v, Bytes32& out) {
  const auto* b = std::get_if<Bytes>(&v.v);
  if (!b || b->size() != 32) return false;
  out = Bytes32::from_span(*b);
  return true;
}

bool get(const abi::AbiValue& v, Address& out) {
  const auto* a = std::get_if<Address>(&v.v);
  if (!a) return false;
  out = *a;
  return true;
}

bool get(const abi::AbiValue& v, bool& out) {
  const auto* b = std::get_if<bool>(&v.v);
  if (!b) return false;
  out = *b;
  return true;
}

}  // namespace han::chain::abiv
