#include "han/chain/audit.h"

#include <algorithm>
#include <map>

#include "abi_values.h"
#include "han/chain/contracts.h"
#include "han/chain/proof_registry.h"
#include "audit_input.h"
#include "han/registry/merkle.h"
#include "han/registry/quorum.h"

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
  const auto q = registry::check_quorum(digest, sigs, {set.members, set.quorum});
  for (const auto& c : q.each) {
    if (c.status != registry::SignerStatus::ok)
      out.push_back({std::string(registry::signer_status_name(c.status)), where, c.detail});
  }
  if (!q.met())
    out.push_back({"quorum_not_met", where,
                   std::to_string(q.signers.size()) + " distinct oracle signers, " + std::to_string(set.quorum) + " required"});
}

void check_entries(const AuditInput& in, const OracleSet& set, AuditReport& r) {
  for (std::uint64_t i = 0; i < in.entries.size(); ++i) {
    const AuditedEntry& e = in.entries[i];
    if (e.attestation) {
      const Bytes32 digest = eip712::digest(*e.attestation, in.domain);
      const std::string where = "entry " + std::to_string(i) + " (episode " + e.attestation->episode_hash.hex() + ")";
      if (digest != e.digest)
        r.findings.push_back({"entry_altered", where, "its fields hash to " + digest.hex() + ", the leaf holds " + e.digest.hex()});
      check_signers(set, digest, e.signatures, where, r.findings);
    } else if (!e.unreadable) {  // a leaf with no fields cannot be recomputed: injected, or its attestation removed
      r.findings.push_back({"attestation_missing", "entry " + std::to_string(i),
                            "no stored attestation for the leaf " + e.digest.hex()});
    }
  }
}

// The log's root at each size the checks need, recomputed from the leaves (never the stored nodes).
std::map<std::uint64_t, Bytes32> roots_at(const AuditInput& in, std::vector<std::uint64_t> sizes) {
  std::map<std::uint64_t, Bytes32> out;
  std::sort(sizes.begin(), sizes.end());
  registry::merkle::RootAccumulator acc;
  std::size_t next = 0;
  for (std::uint64_t n = 0;; ++n) {
    while (next < sizes.size() && sizes[next] == n) out[sizes[next++]] = acc.root();
    if (n == in.entries.size() || next == sizes.size()) break;
    acc.push(registry::merkle::leaf_hash(in.entries[n].digest.view()));
  }
  return out;
}

void check_checkpoints(const AuditInput& in, const OracleSet& set, const std::map<std::uint64_t, Bytes32>& roots,
                       AuditReport& r) {
  for (const auto& cp : in.checkpoints) {
    const std::string where = "checkpoint " + std::to_string(cp.checkpoint.tree_size);
    check_signers(set, eip712::digest(cp.checkpoint, in.domain), cp.signatures, where, r.findings);
    auto root = roots.find(cp.checkpoint.tree_size);
    if (root == roots.end()) {
      r.findings.push_back({"fork", where, "the log has only " + std::to_string(in.entries.size()) + " entries"});
    } else if (root->second != cp.checkpoint.root_hash) {
      r.findings.push_back({"fork", where, "signed root " + cp.checkpoint.root_hash.hex() + " but the log's is " +
                                               root->second.hex()});
    }
  }
}

void check_state(const AuditInput& in, const TrustedCheckpoint& last, const std::map<std::uint64_t, Bytes32>& roots,
                 AuditReport& r) {
  const std::string where = "state " + std::to_string(last.tree_size);
  if (in.entries.size() < last.tree_size) {
    r.findings.push_back({"log_shrunk", where, "the log has " + std::to_string(in.entries.size()) +
                                                   " entries, fewer than the last verified checkpoint"});
    return;
  }
  auto root = roots.find(last.tree_size);
  if (root != roots.end() && root->second != last.root_hash)
    r.findings.push_back({"fork", where, "the log's root at this size is " + root->second.hex() +
                                             ", the last verified was " + last.root_hash.hex()});
}

Status check_anchors(const AuditInput& in, const AuditOptions& o, AuditReport& r) {
  auto anchors = read_anchors(*o.rpc, *o.proof_registry);
  if (!anchors) return anchors.error();
  r.anchors = anchors->size();
  std::vector<std::uint64_t> sizes;
  for (const auto& a : *anchors) sizes.push_back(a.tree_size);
  const auto roots = roots_at(in, sizes);
  std::map<std::uint64_t, Bytes32> ours;
  for (const auto& cp : in.checkpoints) ours[cp.checkpoint.tree_size] = cp.checkpoint.root_hash;
  std::map<std::uint64_t, Bytes32> onchain;
  for (const auto& a : *anchors) {
    onchain[a.tree_size] = a.root_hash;
    const std::string where = "anchor " + std::to_string(a.tree_size) + " (tx " + a.transaction_hash.hex() + ")";
    auto it = ours.find(a.tree_size);
    if (it == ours.end()) {
      auto root = roots.find(a.tree_size);
      if (root == roots.end() || root->second != a.root_hash)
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
  if (o.db_path.empty() == o.gateway_url.empty())
    return make_error("invalid_audit_source", "audit one registry database or one gateway", "db");
  auto in = o.db_path.empty() ? read_audit_gateway(o.gateway_url, o.progress) : read_audit_db(o.db_path, o.progress);
  if (!in) return in.error();
  AuditReport r;
  r.findings = in->findings;
  r.entries = in->entries.size();
  r.checkpoints = in->checkpoints.size();
  std::vector<std::uint64_t> sizes;
  for (const auto& cp : in->checkpoints) sizes.push_back(cp.checkpoint.tree_size);
  if (o.last_verified) sizes.push_back(o.last_verified->tree_size);
  const auto roots = roots_at(*in, sizes);
  check_entries(*in, *set, r);
  check_checkpoints(*in, *set, roots, r);
  if (o.last_verified) check_state(*in, *o.last_verified, roots, r);
  if (o.rpc && o.proof_registry) {
    if (auto s = check_anchors(*in, o, r); !s) return s.error();
  }
  if (r.ok() && !in->checkpoints.empty())
    r.newest_verified = TrustedCheckpoint{in->checkpoints.back().checkpoint.tree_size, in->checkpoints.back().checkpoint.root_hash};
  return r;
}

}  // namespace han::chain
