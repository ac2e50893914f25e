// Co-signer mode (SPEC §3.3, docs/chain.md "Quorum"): a leader's proposal is signed only when this node,
// with its own gate, config and signing record, derives the same digest. The episode is re-parsed and
// re-hashed, the gate re-run, Q recomputed (novelty is the one input taken from the leader: it depends on
// the leader's whole corpus), the attestation rebuilt with the leader's timestamp; a checkpoint only when
// the root recomputed over this node's own copy of the log plus the entries it was sent is the leader's.
#include <cmath>
#include <variant>

#include "han/eip712/oracle_types.h"
#include "han/gateway/signer.h"
#include "pipeline_impl.h"
#include "pipeline_steps.h"
#include "provenance.h"

namespace han::gateway {

namespace {

using nlohmann::json;

Answer refuse(int status, const std::string& code, const std::string& detail, const std::string& field) {
  return error_answer(status, code, detail, field);
}

Answer signed_answer(const Signature& sig, const Address& signer, const Bytes32& digest) {
  return Answer{200, {{"signature", sig.hex()}, {"signer", signer.checksummed()}, {"digest", digest.hex()}}, {}};
}

// Every message field (physics.* inside) where the two attestations differ, with both values.
json differences(const eip712::MotionAttestation& leader, const eip712::MotionAttestation& ours,
                 const eip712::Domain& d) {
  json out = json::array();
  json a = eip712::to_typed_data(leader, d)["message"], b = eip712::to_typed_data(ours, d)["message"];
  for (const auto& [key, value] : a.items()) {
    if (value.is_object()) {
      for (const auto& [k, v] : value.items()) {
        if (b[key][k] != v) out.push_back({{"field", key + "." + k}, {"leader", v}, {"cosigner", b[key][k]}});
      }
    } else if (b[key] != value) {
      out.push_back({{"field", key}, {"leader", value}, {"cosigner", b[key]}});
    }
  }
  return out;
}

Result<Bytes32> digest_field(const json& body) {
  if (!body.contains("digest") || !body["digest"].is_string())
    return make_error("missing_field", "digest is required", "digest");
  auto d = Bytes32::from_hex(body["digest"].get<std::string>());
  if (!d) return make_error("invalid_field", "digest must be 0x + 32 bytes of hex", "digest");
  return *d;
}

Result<std::optional<double>> novelty_field(const json& body) {
  if (!body.contains("novelty") || body["novelty"].is_null()) return std::optional<double>();
  if (!body["novelty"].is_number()) return make_error("invalid_field", "novelty must be a number or null", "novelty");
  const double n = body["novelty"].get<double>();
  if (!(n >= 0 && n <= 1)) return make_error("invalid_field", "novelty must be in [0, 1]", "novelty");
  return std::optional<double>(n);
}

Status check_skew(const Pipeline::Impl& p, std::uint64_t timestamp) {
  const std::uint64_t now = p.now(), skew = p.deps.config.quorum.max_skew_s;
  if (timestamp + skew < now || timestamp > now + skew)
    return make_error("timestamp_skew", "the proposed timestamp is more than " + std::to_string(skew) +
                                            " s from this co-signer's clock", "timestamp");
  return ok_status();
}

// Reserve in this node's signing record, sign, record, then answer: never two digests for one subject.
Answer reserve_and_sign(const Pipeline::Impl& p, registry::SigningKind kind, ByteView subject, const Bytes32& digest,
                        std::uint64_t timestamp) {
  registry::Registry& reg = *p.deps.registry;
  auto reserved = reg.reserve_signing(kind, subject, digest, timestamp);
  if (!reserved) return answer_error(reserved.error());
  std::vector<Signature> sigs = reserved->signatures;
  if (sigs.empty()) {
    auto made = p.deps.signer->sign(digest);
    if (!made) return answer_error(made.error());
    auto recorded = reg.record_signature(kind, subject, digest, *made);
    if (!recorded) return answer_error(recorded.error());
    sigs = *recorded;
  }
  return signed_answer(sigs.front(), p.deps.signer->addresses().front(), digest);
}

// An episode this node already co-signed: the same digest gets the recorded signature, another one never.
std::optional<Answer> already_signed(const Pipeline::Impl& p, const Bytes32& episode_hash, const Bytes32& digest) {
  auto earlier = p.deps.registry->signing_reservation(registry::SigningKind::attestation, episode_hash.view());
  if (!earlier) return answer_error(earlier.error());
  if (!*earlier || (*earlier)->signatures.empty()) return std::nullopt;
  if ((*earlier)->digest != digest)
    return refuse(409, "signing_conflict", "this co-signer signed another attestation of this episode", "digest");
  return signed_answer((*earlier)->signatures.front(), p.deps.signer->addresses().front(), digest);
}

// The leader's typed data and digest, read under this node's domain.
Result<eip712::MotionAttestation> proposed_attestation(const Pipeline::Impl& p, const json& body,
                                                       const Bytes32& digest) {
  if (!body.contains("attestation") || !body["attestation"].is_object())
    return make_error("missing_field", "attestation (typed data) is required", "attestation");
  auto att = eip712::motion_attestation_from_typed_data(body["attestation"], p.domain());
  if (!att) return make_error(att.error().code, att.error().detail, "attestation." + att.error().field);
  if (eip712::digest(*att, p.domain()) != digest)
    return make_error("invalid_field", "digest is not the digest of the attestation", "digest");
  return att;
}

// The leader's `deviceBinding` {typedData, signature} (POST /v1/devices' document, from the leader's
// registry): a co-signer trusts it only because the contributor signed it.
Result<registry::Registry::StoredBinding> forwarded_binding(const Pipeline::Impl& p, const json& body) {
  if (!body.contains("deviceBinding") || !body["deviceBinding"].is_object())
    return make_error("missing_field", "deviceBinding {typedData, signature} is required", "deviceBinding");
  const json& doc = body["deviceBinding"];
  if (!doc.contains("typedData") || !doc["typedData"].is_object())
    return make_error("missing_field", "deviceBinding.typedData (a DeviceBinding document) is required",
                      "deviceBinding.typedData");
  auto binding = eip712::device_binding_from_typed_data(doc["typedData"], p.domain());
  if (!binding) return make_error(binding.error().code, binding.error().detail, "deviceBinding.typedData." + binding.error().field);
  auto sig = Signature::from_hex(doc.contains("signature") && doc["signature"].is_string() ? doc["signature"].get<std::string>() : "");
  if (!sig) return make_error("invalid_signature", "deviceBinding.signature: " + sig.error().detail, "deviceBinding.signature");
  if (auto s = registry::check_binding_signature(*binding, *sig, p.domain()); !s)
    return make_error(s.error().code, s.error().detail, "deviceBinding.signature");
  return registry::Registry::StoredBinding{*binding, *sig};
}

// Step 3 as the leader runs it, against this node's registry and clock; a device it holds no binding of
// is looked up in the forwarded one (`new_binding`: to record once the episode is signed).
Result<Address> cosigner_provenance(const Pipeline::Impl& p, const Assessed& a,
                                    const registry::Registry::StoredBinding& forwarded, bool& new_binding) {
  const registry::Registry& reg = *p.deps.registry;
  const BoundTo bound_to = [&](const Address& device) -> Result<std::optional<Address>> {
    auto own = reg.device_contributor(device);
    if (!own || *own || device != forwarded.binding.device) return own;
    new_binding = true;
    return std::optional<Address>(forwarded.binding.contributor);
  };
  return check_provenance(a.request, a.episode_hash, p.domain(), bound_to, p.deps.config.episodes, p.now());
}

}  // namespace

Answer Pipeline::cosign_attestation(const nlohmann::json& body) const {
  using namespace submit_steps;  // the submit path's steps, re-run on the leader's request
  const Impl& p = *impl_;
  if (!is_cosigner()) return refuse(409, "not_cosigner", "this node is not a co-signer", "");
  auto digest = digest_field(body);
  if (!digest) return answer_error(digest.error());
  auto proposed = proposed_attestation(p, body, *digest);
  if (!proposed) return answer_error(proposed.error());
  auto novelty = novelty_field(body);
  if (!novelty) return answer_error(novelty.error());
  if (!body.contains("episode") || !body["episode"].is_object())
    return refuse(400, "missing_field", "episode (the leader's request) is required", "episode");
  auto a = parse_and_hash(p, body["episode"]);
  if (!a) return answer_error(Error{a.error().code, a.error().detail, "episode." + a.error().field});
  auto binding = forwarded_binding(p, body);
  if (!binding) return answer_error(binding.error());
  bool new_binding = false;
  auto device = cosigner_provenance(p, *a, *binding, new_binding);
  if (!device) return answer_error(Error{device.error().code, device.error().detail, "episode." + device.error().field});
  a->device = *device;
  EpisodeLocks::Guard guard(p.locks, a->episode_hash);
  if (auto done = already_signed(p, a->episode_hash, *digest)) return *done;
  if (auto s = check_skew(p, proposed->timestamp); !s) return answer_error(s.error());
  a->novelty = *novelty;
  if (auto s = gate_and_quality(p, *a); !s) return answer_error(s.error());
  const auto ours = attestation_of(*a, proposed->timestamp);
  const json diff = differences(*proposed, ours, p.domain());
  if (!diff.empty()) {
    // Another validatorId explains every other difference: it is the field named.
    const bool other_gate = proposed->validator_id != ours.validator_id;
    Answer refused = refuse(409, "attestation_differs",
                            "this co-signer derives another attestation (its validatorId " + a->gate.validator_id.hex() + ")",
                            other_gate ? "validatorId" : diff.front()["field"].get<std::string>());
    refused.body["differences"] = diff;
    refused.body["validatorId"] = a->gate.validator_id.hex();
    return refused;
  }
  if (new_binding) {
    // One device, one contributor on this node too (a concurrent episode may have recorded it: no-op).
    if (auto s = p.deps.registry->bind_device(binding->binding, binding->signature); !s) return answer_error(s.error());
  }
  return reserve_and_sign(p, registry::SigningKind::attestation, a->episode_hash.view(), *digest, ours.timestamp);
}

namespace {

// The signing record's subject of a checkpoint (as the registry keys its own): 8 bytes big-endian.
Bytes tree_size_subject(std::uint64_t size) {
  Bytes out(8);
  for (int i = 7; i >= 0; --i, size >>= 8) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(size);
  return out;
}

// 0x-hex digests of `body[name]`, at most `limit` of them: the size is checked before any is read, so a
// request never makes this node hold more than one page.
Result<std::vector<Bytes32>> digests_field(const json& body, const std::string& name, std::uint64_t limit) {
  if (!body.contains(name) || !body[name].is_array())
    return make_error("missing_field", name + " (an array of 0x-hex digests) is required", name);
  const json& arr = body[name];
  if (arr.size() > limit)
    return make_error("too_many_entries", name + " holds " + std::to_string(arr.size()) + " items, at most " +
                                              std::to_string(limit) + " per request", name);
  std::vector<Bytes32> out;
  out.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    auto d = Bytes32::from_hex(arr[i].is_string() ? arr[i].get<std::string>() : std::string());
    if (!d) return make_error("invalid_field", "an item must be 0x + 32 bytes of hex", name + "[" + std::to_string(i) + "]");
    out.push_back(*d);
  }
  return out;
}

// A refusal as its answer; too many entries (413) says the limit, so a leader can page smaller.
Answer digests_refusal(const Error& e, std::uint64_t limit) {
  Answer a = answer_error(e);
  if (e.code == "too_many_entries") a.body["limit"] = limit;
  return a;
}

// The leader's entries [start, start + n) against the leaves this node holds: the overlap must agree.
// Returns the leaves this node does not hold yet.
Result<std::vector<Bytes32>> unheld_leaves(const CosignLog& log, std::uint64_t start, const std::vector<Bytes32>& entries) {
  if (start > log.size())
    return make_error("entries_missing", "this co-signer holds " + std::to_string(log.size()) + " leaves", "start");
  const std::uint64_t end = start + entries.size();
  for (std::uint64_t i = start; i < std::min(log.size(), end); ++i) {
    if (entries[i - start] != log.leaf(i))
      return make_error("log_fork", "entry " + std::to_string(i) + " differs from the one this co-signer holds",
                        "entries[" + std::to_string(i - start) + "]");
  }
  if (end <= log.size()) return std::vector<Bytes32>{};
  return std::vector<Bytes32>(entries.begin() + static_cast<std::ptrdiff_t>(log.size() - start), entries.end());
}

// The leader's proposal common to both checkpoint endpoints: the checkpoint under this node's domain,
// its digest, `start` and at most one page of entries.
struct CheckpointProposal {
  eip712::LogCheckpoint checkpoint;
  Bytes32 digest;
  std::uint64_t start = 0;
  std::vector<Bytes32> entries;
};

// What the entries of a proposal reach: a page ends at or before the checkpoint's treeSize (and holds one
// entry at least); the rest, in the checkpoint request, ends exactly at it.
enum class Reach { page, rest };

std::optional<Answer> beyond_reach(const CheckpointProposal& c, Reach reach) {
  const std::uint64_t end = c.start + c.entries.size();
  if (reach == Reach::page && (c.entries.empty() || end > c.checkpoint.tree_size))
    return refuse(400, "invalid_field", "a page holds 1 or more entries and ends at or before treeSize", "entries");
  if (reach == Reach::rest && end != c.checkpoint.tree_size)
    return refuse(400, "invalid_field", "start + entries must equal the checkpoint's treeSize", "entries");
  return std::nullopt;
}

// Both checkpoint endpoints' first steps: this node a co-signer, the proposal read, its entries within `reach`.
std::variant<CheckpointProposal, Answer> read_proposal(const Pipeline::Impl& p, const json& body, Reach reach) {
  if (!p.cosign_log) return refuse(409, "not_cosigner", "this node is not a co-signer", "");
  auto digest = digest_field(body);
  if (!digest) return answer_error(digest.error());
  if (!body.contains("checkpoint") || !body["checkpoint"].is_object())
    return refuse(400, "missing_field", "checkpoint (typed data) is required", "checkpoint");
  auto cp = eip712::log_checkpoint_from_typed_data(body["checkpoint"], p.domain());
  if (!cp) return answer_error(Error{cp.error().code, cp.error().detail, "checkpoint." + cp.error().field});
  if (eip712::digest(*cp, p.domain()) != *digest)
    return refuse(400, "invalid_field", "digest is not the digest of the checkpoint", "digest");
  if (!body.contains("start") || !body["start"].is_number_unsigned())
    return refuse(400, "missing_field", "start (the first entry's index) is required", "start");
  const std::uint64_t limit = p.deps.config.quorum.page_entries;
  auto entries = digests_field(body, "entries", limit);
  if (!entries) return digests_refusal(entries.error(), limit);
  CheckpointProposal c{*cp, *digest, body["start"].get<std::uint64_t>(), std::move(*entries)};
  if (auto refused = beyond_reach(c, reach)) return *refused;
  return c;
}

// Refusals that hold for any proposal of this checkpoint: another one of its size signed before.
std::optional<Answer> signed_other(const Pipeline::Impl& p, const CheckpointProposal& c,
                                   std::optional<registry::SigningReservation>* earlier = nullptr) {
  auto found = p.deps.registry->signing_reservation(registry::SigningKind::checkpoint, tree_size_subject(c.checkpoint.tree_size));
  if (!found) return answer_error(found.error());
  if (*found && (*found)->digest != c.digest)
    return refuse(409, "signing_conflict", "this co-signer signed another checkpoint of this tree size", "digest");
  if (earlier) *earlier = std::move(*found);
  return std::nullopt;
}

Answer unheld_refusal(const Error& e, const CosignLog& held) {
  Answer a = answer_error(e);
  if (e.code == "entries_missing") a.body["holds"] = held.size();
  return a;
}

Answer root_differs(const Bytes32& leader, const Bytes32& ours, const std::string& detail) {
  Answer a = refuse(409, "checkpoint_differs", detail, "rootHash");
  a.body["differences"] = json::array({{{"field", "rootHash"}, {"leader", leader.hex()}, {"cosigner", ours.hex()}}});
  return a;
}

constexpr std::uint64_t kMaxConsistencyProof = 128;  // 2·log2(2^64): a longer proof is wrong at any size

// The page's end against the checkpoint: the tree this node would hold (its own root over its leaves and
// the page) must be a prefix of the leader's (an RFC 6962 consistency proof from it to rootHash).
Status prefix_of_checkpoint(const Bytes32& ours, std::uint64_t end, const eip712::LogCheckpoint& cp, const json& body) {
  auto proof = digests_field(body, "consistency", kMaxConsistencyProof);
  if (!proof) return proof.error();
  const auto bytes = registry::merkle::to_bytes(*proof);
  if (auto s = registry::merkle::verify_consistency(end, cp.tree_size, bytes, ours.view(), cp.root_hash.view()); !s)
    return make_error("checkpoint_differs", "the tree over this co-signer's leaves and the page is not a prefix of rootHash (" +
                                                s.error().code + ")", "rootHash");
  return ok_status();
}

}  // namespace

Answer Pipeline::cosign_entries(const nlohmann::json& body) const {
  const Impl& p = *impl_;
  auto read = read_proposal(p, body, Reach::page);
  if (auto* a = std::get_if<Answer>(&read)) return *a;
  const CheckpointProposal& c = std::get<CheckpointProposal>(read);
  const std::uint64_t end = c.start + c.entries.size();

  std::lock_guard lock(p.cosign_checkpoint_mu);
  CosignLog& held = *p.cosign_log;
  std::optional<registry::SigningReservation> earlier;
  if (auto refused = signed_other(p, c, &earlier)) return *refused;
  // As for the checkpoint itself: a page under a checkpoint of any timestamp would let a leader key
  // append leaves under a fabricated tree whenever it likes, and no timestamp would date it.
  if (!earlier) {
    if (auto s = check_skew(p, c.checkpoint.timestamp); !s) return answer_error(s.error());
  }
  auto fresh = unheld_leaves(held, c.start, c.entries);
  if (!fresh) return unheld_refusal(fresh.error(), held);
  if (!fresh->empty()) {
    const Bytes32 ours = held.root_with(held.size(), *fresh);
    if (auto s = prefix_of_checkpoint(ours, end, c.checkpoint, body); !s) {
      if (s.error().code != "checkpoint_differs") return digests_refusal(s.error(), kMaxConsistencyProof);
      return root_differs(c.checkpoint.root_hash, ours, s.error().detail);
    }
    // Proven leaves of the tree the leader proposes: kept, so a restart resumes from here.
    if (auto s = held.append(*fresh); !s) return answer_error(s.error());
  }
  return Answer{200, {{"holds", held.size()}, {"treeSize", c.checkpoint.tree_size}}, {}};
}

Answer Pipeline::cosign_checkpoint(const nlohmann::json& body) const {
  const Impl& p = *impl_;
  auto read = read_proposal(p, body, Reach::rest);
  if (auto* a = std::get_if<Answer>(&read)) return *a;
  const CheckpointProposal& c = std::get<CheckpointProposal>(read);

  std::lock_guard lock(p.cosign_checkpoint_mu);
  CosignLog& held = *p.cosign_log;
  std::optional<registry::SigningReservation> earlier;
  if (auto refused = signed_other(p, c, &earlier)) return *refused;
  auto fresh = unheld_leaves(held, c.start, c.entries);
  if (!fresh) return unheld_refusal(fresh.error(), held);
  const Bytes32 root = held.root_with(std::min(held.size(), c.checkpoint.tree_size), *fresh);
  if (root != c.checkpoint.root_hash)
    return root_differs(c.checkpoint.root_hash, root, "the root over the entries is not the leader's");
  if (!earlier) {
    if (auto s = check_skew(p, c.checkpoint.timestamp); !s) return answer_error(s.error());
  }
  if (auto s = held.append(*fresh); !s) return answer_error(s.error());
  return reserve_and_sign(p, registry::SigningKind::checkpoint, tree_size_subject(c.checkpoint.tree_size), c.digest,
                          c.checkpoint.timestamp);
}

}  // namespace han::gateway
