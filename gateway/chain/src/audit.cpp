#include "han/chain/audit.h"

#include <algorithm>
#include <map>

#include "abi_values.h"
#include "han/chain/contracts.h"
#include "han/chain/proof_registry.h"
#include "han/registry/integrity.h"
#include "han/registry/registry.h"

namespace han::chain {

namespace {

struct OracleSet {
  std::vector<Address> members;
  std::size_t quorum = 0;
};

Result<abi::AbiValue> view(RpcClient& rpc, const Address& at, std::string_view function) {
  auto f = contract_function("ProofRegistry", function);
  if (!f) return f.error();
  auto out = rpc.eth_call({std::nullopt, at, f->encode_call({}).value(), 0});
  if (!out) return out.error();
  auto decoded = f->decode_output(*out);
  if (!decoded || decoded->size() != 1)
    return make_error("invalid_abi_data", std::string(function) + " returned no value", "result");
  return decoded->front();
}

Result<OracleSet> oracle_set(const AuditOptions& o) {
  OracleSet set{o.oracles, o.quorum};
  if (!set.members.empty() && set.quorum > 0) return set;
  if (!o.rpc || !o.proof_registry)
    return make_error("no_oracle_set", "give the oracle set and quorum, or an RPC node and ProofRegistry", "oracles");
  if (set.members.empty()) {
    auto v = view(*o.rpc, *o.proof_registry, "oracleSet");
    if (!v) return v.error();
    const auto* items = std::get_if<std::vector<abi::AbiValue>>(&v->v);
    for (const auto& item : items ? *items : std::vector<abi::AbiValue>{}) {
      Address a;
      if (abiv::get(item, a)) set.members.push_back(a);
    }
  }
  if (set.quorum == 0) {
    auto v = view(*o.rpc, *o.proof_registry, "quorum");
    std::uint64_t m = 0;
    if (!v) return v.error();
    if (!abiv::get(*v, m)) return make_error("invalid_abi_data", "quorum is not a number", "result");
    set.quorum = m;
  }
  if (set.members.empty() || set.quorum == 0 || set.quorum > set.members.size())
    return make_error("no_oracle_set", "the oracle set is empty or its quorum is out of range", "oracles");
  return set;
}

void check_signers(const OracleSet& set, const Bytes32& digest, const std::vector<Signature>& sigs,
                   const std::string& where, std::vector<Finding>& out) {
  std::vector<Address> seen;
  for (const auto& sig : sigs) {
    auto signer = recover_signer(digest, sig);
    if (!signer) {
      out.push_back({"bad_signature", where, signer.error().detail});
      continue;
    }
    if (std::find(set.members.begin(), set.members.end(), *signer) == set.members.end()) {
      out.push_back({"signer_not_oracle", where, "signed by " + signer->checksummed() + ", not in the oracle set"});
    } else if (std::find(seen.begin(), seen.end(), *signer) != seen.end()) {
      out.push_back({"duplicate_signer", where, signer->checksummed() + " signed twice"});
    } else {
      seen.push_back(*signer);
    }
  }
  if (seen.size() < set.quorum)
    out.push_back({"quorum_not_met", where,
                   std::to_string(seen.size()) + " distinct oracle signers, " + std::to_string(set.quorum) + " required"});
}

void check_entries(const registry::Registry& reg, const OracleSet& set, const AuditOptions& o, AuditReport& r) {
  const auto& domain = reg.config().domain;
  for (std::uint64_t i = 0; i < r.entries; ++i) {
    auto stored = reg.attestation_at(i);
    if (stored && *stored) {
      check_signers(set, eip712::digest((*stored)->attestation, domain), (*stored)->signatures,
                    "entry " + std::to_string(i) + " (episode " + (*stored)->attestation.episode_hash.hex() + ")",
                    r.findings);
    }
    if (o.progress) o.progress(i + 1, r.entries);
  }
}

void check_checkpoints(const registry::Registry& reg, const OracleSet& set,
                       const std::vector<registry::StoredCheckpoint>& cps, AuditReport& r) {
  for (const auto& cp : cps) {
    const std::string where = "checkpoint " + std::to_string(cp.checkpoint.tree_size);
    check_signers(set, eip712::digest(cp.checkpoint, reg.config().domain), cp.signatures, where, r.findings);
    auto root = reg.log_root(cp.checkpoint.tree_size);
    if (!root) {
      r.findings.push_back({"fork", where, "the log has no tree of this size (" + root.error().detail + ")"});
    } else if (*root != cp.checkpoint.root_hash) {
      r.findings.push_back({"fork", where, "signed root " + cp.checkpoint.root_hash.hex() + " but the log's is " +
                                               root->hex()});
    }
  }
}

void check_state(const registry::Registry& reg, const TrustedCheckpoint& last, AuditReport& r) {
  const std::string where = "state " + std::to_string(last.tree_size);
  if (r.entries < last.tree_size) {
    r.findings.push_back({"log_shrunk", where, "the log has " + std::to_string(r.entries) +
                                                   " entries, fewer than the last verified checkpoint"});
    return;
  }
  auto root = reg.log_root(last.tree_size);
  if (root && *root != last.root_hash)
    r.findings.push_back({"fork", where, "the log's root at this size is " + root->hex() +
                                             ", the last verified was " + last.root_hash.hex()});
}

Status check_anchors(const registry::Registry& reg, const AuditOptions& o,
                     const std::vector<registry::StoredCheckpoint>& cps, AuditReport& r) {
  auto anchors = read_anchors(*o.rpc, *o.proof_registry);
  if (!anchors) return anchors.error();
  r.anchors = anchors->size();
  std::map<std::uint64_t, Bytes32> ours;
  for (const auto& cp : cps) ours[cp.checkpoint.tree_size] = cp.checkpoint.root_hash;
  std::map<std::uint64_t, Bytes32> onchain;
  for (const auto& a : *anchors) {
    onchain[a.tree_size] = a.root_hash;
    const std::string where = "anchor " + std::to_string(a.tree_size) + " (tx " + a.transaction_hash.hex() + ")";
    auto it = ours.find(a.tree_size);
    if (it == ours.end()) {
      auto root = reg.log_root(a.tree_size);
      if (!root || *root != a.root_hash)
        r.findings.push_back({"anchor_without_checkpoint", where, "on-chain root " + a.root_hash.hex() +
                                                                      " matches no checkpoint or tree of the log"});
    } else if (it->second != a.root_hash) {
      r.findings.push_back({"anchor_mismatch", where, "on-chain root " + a.root_hash.hex() +
                                                          ", the log's checkpoint has " + it->second.hex()});
    }
  }
  for (const auto& [size, root] : ours) r.unanchored_checkpoints += onchain.count(size) == 0;
  return ok_status();
}

}  // namespace

Result<AuditReport> audit(const AuditOptions& o) {
  auto set = oracle_set(o);
  if (!set) return set.error();
  auto integrity = registry::check_integrity(o.db_path);
  if (!integrity) return integrity.error();
  auto reg = registry::Registry::open_read_only(o.db_path);
  if (!reg) return reg.error();
  AuditReport r;
  for (const auto& f : integrity->failures) r.findings.push_back({"integrity", "database", f});
  auto size = (*reg)->log_size();
  auto cps = (*reg)->checkpoints();
  if (!size) return size.error();
  if (!cps) return cps.error();
  r.entries = *size;
  r.checkpoints = cps->size();
  check_entries(**reg, *set, o, r);
  check_checkpoints(**reg, *set, *cps, r);
  if (o.last_verified) check_state(**reg, *o.last_verified, r);
  if (o.rpc && o.proof_registry) {
    if (auto s = check_anchors(**reg, o, *cps, r); !s) return s.error();
  }
  if (r.ok() && !cps->empty()) r.newest_verified = TrustedCheckpoint{cps->back().checkpoint.tree_size,
                                                                     cps->back().checkpoint.root_hash};
  return r;
}

}  // namespace han::chain
