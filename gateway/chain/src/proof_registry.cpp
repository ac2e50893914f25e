#include "han/chain/proof_registry.h"

#include "abi_values.h"
#include "han/chain/contracts.h"

namespace han::chain {

using abi::AbiValue;

namespace {

AbiValue attestation_value(const eip712::MotionAttestation& a) {
  const auto& p = a.physics;
  AbiValue physics = AbiValue::list({AbiValue::boolean(p.survived), abiv::u(p.tracked_ms),
                                     abiv::u(p.mpjpe_micrometers), abiv::u(p.foot_skate_micrometers_per_second),
                                     abiv::u(p.residual_bps), abiv::u(p.assist_bps)});
  return AbiValue::list({abiv::b32(a.episode_hash), abiv::addr(a.contributor), abiv::b32(a.task_id),
                         abiv::u(a.quality_bps), std::move(physics), abiv::u(a.band), abiv::b32(a.validator_id),
                         abiv::u(a.timestamp)});
}

Result<Anchor> anchor_from_log(const abi::Event& event, const Log& log) {
  auto values = event.decode(log.topics, log.data);
  if (!values) return values.error();
  Anchor a;
  const auto& v = *values;  // treeSize, rootHash, timestamp, digest, submitter, signers
  if (v.size() != 6 || !abiv::get(v[0], a.tree_size) || !abiv::get(v[1], a.root_hash) ||
      !abiv::get(v[2], a.timestamp) || !abiv::get(v[3], a.digest) || !abiv::get(v[4], a.submitter) ||
      !abiv::get(v[5], a.signers))
    return make_error("invalid_abi_data", "CheckpointAnchored has unexpected fields", "log");
  a.block_number = log.block_number;
  a.transaction_hash = log.transaction_hash;
  return a;
}

}  // namespace

Result<Bytes> anchor_checkpoint_call(const registry::StoredCheckpoint& c) {
  auto f = contract_function("ProofRegistry", "anchorCheckpoint");
  if (!f) return f.error();
  return f->encode_call({abiv::u(c.checkpoint.tree_size), abiv::b32(c.checkpoint.root_hash),
                         abiv::u(c.checkpoint.timestamp), abiv::signatures(c.signatures)});
}

Result<bool> verify_attestation_onchain(RpcClient& rpc, const Address& proof_registry,
                                        const eip712::MotionAttestation& attestation,
                                        const std::vector<Signature>& signatures) {
  auto f = contract_function("ProofRegistry", "verifyAttestation");
  if (!f) return f.error();
  auto data = f->encode_call({attestation_value(attestation), abiv::signatures(signatures)});
  if (!data) return data.error();
  auto out = rpc.eth_call({std::nullopt, proof_registry, *data, 0});
  if (!out) return out.error();
  auto decoded = f->decode_output(*out);
  bool ok = false;
  if (!decoded || decoded->size() != 1 || !abiv::get(decoded->front(), ok))
    return make_error("invalid_abi_data", "verifyAttestation returned no bool", "result");
  return ok;
}

Result<std::vector<Anchor>> read_anchors(RpcClient& rpc, const Address& proof_registry, std::uint64_t from_block) {
  auto event = contract_event("ProofRegistry", "CheckpointAnchored");
  if (!event) return event.error();
  auto logs = rpc.get_logs({{proof_registry}, {event->topic0()}, from_block, std::nullopt});
  if (!logs) return logs.error();
  std::vector<Anchor> out;
  for (const auto& log : *logs) {
    if (log.removed) continue;
    auto a = anchor_from_log(*event, log);
    if (!a) return a.error();
    out.push_back(*a);
  }
  return out;
}

Result<Bytes32> anchored_root(RpcClient& rpc, const Address& proof_registry, std::uint64_t tree_size) {
  auto f = contract_function("ProofRegistry", "rootOf");
  if (!f) return f.error();
  auto data = f->encode_call({abiv::u(tree_size)});
  if (!data) return data.error();
  auto out = rpc.eth_call({std::nullopt, proof_registry, *data, 0});
  if (!out) return out.error();
  auto decoded = f->decode_output(*out);
  Bytes32 root;
  if (!decoded || decoded->size() != 1 || !abiv::get(decoded->front(), root))
    return make_error("invalid_abi_data", "rootOf returned no bytes32", "result");
  return root;
}

}  // namespace han::chain
