// Internal: AbiValue builders and readers for the types the contracts use.
#pragma once

#include "han/eip712/abi.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/uint256.h"

namespace han::chain::abiv {

inline abi::AbiValue u(const uint256& v) { return abi::AbiValue::integer(abi::Int(v)); }
inline abi::AbiValue u(std::uint64_t v) { return abi::AbiValue::integer(abi::Int(v)); }
inline abi::AbiValue b32(const Bytes32& b) { return abi::AbiValue::bytes(Bytes(b.bytes.begin(), b.bytes.end())); }
inline abi::AbiValue addr(const Address& a) { return abi::AbiValue::address(a); }
abi::AbiValue signatures(const std::vector<Signature>& sigs);

/// Readers for decoded values; false when the value has another kind (or does not fit).
bool get(const abi::AbiValue& v, uint256& out);
bool get(const abi::AbiValue& v, std::uint64_t& out);
bool get(const abi::AbiValue& v, Bytes32& out);
bool get(const abi::AbiValue& v, Address& out);
bool get(const abi::AbiValue& v, bool& out);

}  // namespace han::chain::abiv
