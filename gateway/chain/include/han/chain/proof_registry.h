// The gateway's side of ProofRegistry (contracts_abi/src/ProofRegistry.sol): anchoring calls, the
// verifyAttestation view, and the CheckpointAnchored events read back with eth_getLogs.
#pragma once

#include <vector>

#include "han/chain/rpc_client.h"
#include "han/eip712/oracle_types.h"
#include "han/registry/records.h"

namespace han::chain {

/// anchorCheckpoint(treeSize, rootHash, timestamp, signatures) call data.
Result<Bytes> anchor_checkpoint_call(const registry::StoredCheckpoint& checkpoint);

/// ProofRegistry.verifyAttestation(attestation, signatures) at the latest block.
Result<bool> verify_attestation_onchain(RpcClient& rpc, const Address& proof_registry,
                                        const eip712::MotionAttestation& attestation,
                                        const std::vector<Signature>& signatures);

/// One CheckpointAnchored event.
struct Anchor {
  std::uint64_t tree_size = 0;
  Bytes32 root_hash;
  std::uint64_t timestamp = 0;
  Bytes32 digest;
  Address submitter;
  std::uint64_t signers = 0;
  std::uint64_t block_number = 0;
  Bytes32 transaction_hash;
};

/// Every CheckpointAnchored event of `proof_registry` from `from_block` to the latest block.
Result<std::vector<Anchor>> read_anchors(RpcClient& rpc, const Address& proof_registry, std::uint64_t from_block = 0);

/// ProofRegistry.rootOf(treeSize): the anchored root, zero when none.
Result<Bytes32> anchored_root(RpcClient& rpc, const Address& proof_registry, std::uint64_t tree_size);

}  // namespace han::chain
