// EIP-1559 (type 2) transactions: RLP encoding, signing with a PrivateKey, decoding and sender recovery.
#pragma once

#include <optional>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/uint256.h"

namespace han::tx {

struct AccessListEntry {
  Address address;
  std::vector<Bytes32> storage_keys;
  bool operator==(const AccessListEntry&) const = default;
};

struct Eip1559Transaction {
  uint256 chain_id = 1;
  std::uint64_t nonce = 0;
  uint256 max_priority_fee_per_gas = 0;
  uint256 max_fee_per_gas = 0;
  std::uint64_t gas_limit = 21000;
  std::optional<Address> to;  ///< nullopt: contract creation
  uint256 value = 0;
  Bytes data;
  std::vector<AccessListEntry> access_list;

  /// 0x02 ‖ rlp([chainId, nonce, maxPriorityFeePerGas, maxFeePerGas, gasLimit, to, value, data, accessList]).
  Bytes unsigned_payload() const;
  /// keccak256(unsigned_payload()): what the sender signs.
  Bytes32 signing_hash() const;
  bool operator==(const Eip1559Transaction&) const = default;
};

struct SignedTransaction {
  Eip1559Transaction tx;
  std::uint8_t y_parity = 0;
  Bytes32 r;
  Bytes32 s;

  /// 0x02 ‖ rlp([…fields, yParity, r, s]): what eth_sendRawTransaction takes.
  Bytes raw() const;
  /// keccak256(raw()): the transaction hash.
  Bytes32 hash() const;
  /// The signer (refuses high-s like recover_signer).
  Result<Address> sender() const;
};

/// Signs deterministically (RFC 6979, low-s).
SignedTransaction sign(const Eip1559Transaction& tx, const PrivateKey& key);

/// Parses a raw signed type-2 transaction strictly (`invalid_transaction` / `invalid_rlp`, naming the field).
Result<SignedTransaction> decode_signed(ByteView raw);

}  // namespace han::tx
