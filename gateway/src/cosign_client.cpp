#include "cosign_client.h"

#include <algorithm>
#include <chrono>
#include <future>

#include "han/chain/http_client.h"
#include "han/gateway/signer.h"

namespace han::gateway {

namespace {

using nlohmann::json;

std::string refusal_of(const std::string& url, const chain::HttpResponse& res) {
  const json body = json::parse(res.body, nullptr, false);
  if (!body.is_object() || !body.contains("error")) return url + ": HTTP " + std::to_string(res.status);
  std::string text = url + ": " + body["error"].get<std::string>();
  if (body.contains("differences") && body["differences"].is_array()) {
    for (const auto& d : body["differences"]) {
      text += " (" + d.value("field", "") + ": leader " + d.value("leader", json()).dump() + ", co-signer " +
              d.value("cosigner", json()).dump() + ")";
    }
  } else if (body.contains("detail") && body["detail"].is_string()) {
    text += " (" + body["detail"].get<std::string>() + ")";
  }
  return text;
}

// The leaf digests [start, end) as 0x-hex: one page, read in bounded log reads.
Result<json> entries_from(const registry::Registry& reg, std::uint64_t start, std::uint64_t end) {
  json out = json::array();
  while (start < end) {
    auto page = reg.log_entries(start, std::min(end - start, registry::kMaxLogEntries));
    if (!page) return page.error();
    if (page->empty()) return make_error("entries_missing", "the log ends before the checkpoint's size", "entries");
    for (const auto& e : *page) out.push_back(e.hex());
    start += page->size();
  }
  return out;
}

// The co-signer's number `key` in a refusal whose error is `code` (entries_missing → holds,
// too_many_entries → limit), if it says one.
std::optional<std::uint64_t> refusal_number(const json& refused, const std::string& code, const std::string& key) {
  if (!refused.is_object() || refused.value("error", "") != code) return std::nullopt;
  if (!refused.contains(key) || !refused[key].is_number_unsigned()) return std::nullopt;
  return refused[key].get<std::uint64_t>();
}

// A refusal that says where to go on from: a co-signer holding fewer leaves than `start` (a restart, a new
// node, a lost disk), or taking smaller pages than `page`. False: nothing to go on with.
bool resume_point(const json& refused, std::uint64_t& start, std::uint64_t& page) {
  if (auto holds = refusal_number(refused, "entries_missing", "holds"); holds && *holds < start) {
    start = *holds;
    return true;
  }
  if (auto limit = refusal_number(refused, "too_many_entries", "limit"); limit && *limit >= 1 && *limit < page) {
    page = *limit;
    return true;
  }
  return false;
}

// The router of a co-signer of the previous version, which has no /v1/cosign/entries.
bool no_such_endpoint(const json& refused) { return refused.is_object() && refused.value("error", "") == "not_found"; }

}  // namespace

CosignClient::CosignClient(registry::OracleSet set, Address own, std::vector<Peer> peers, unsigned timeout_ms,
                           std::uint64_t page_entries)
    : set_(std::move(set)), own_(own), peers_(std::move(peers)), timeout_ms_(timeout_ms), page_entries_(page_entries) {}

Result<std::shared_ptr<CosignClient>> CosignClient::create(const QuorumConfig& q, const Address& own) {
  registry::OracleSet set{q.oracles, q.m};
  if (auto s = registry::check_oracle_set(set); !s) return s.error();
  if (std::find(set.members.begin(), set.members.end(), own) == set.members.end())
    return make_error("config_invalid", "quorum.oracles: this node's oracle " + own.checksummed() + " is not in the set",
                      "quorum.oracles");
  std::vector<Peer> peers;
  for (const auto& c : q.cosigners) {
    if (auto u = chain::parse_http_url(c.url); !u)
      return make_error("config_invalid", "quorum.cosigners: " + u.error().detail, "quorum.cosigners");
    auto key = read_password_file(c.key_file);
    if (!key) return make_error(key.error().code, "quorum.cosigners key_file: " + key.error().detail, "quorum.cosigners");
    peers.push_back({c.url, std::string(key->view())});
  }
  return std::shared_ptr<CosignClient>(new CosignClient(std::move(set), own, std::move(peers), q.timeout_ms,
                                                         std::max<std::uint64_t>(q.page_entries, 1)));
}

Result<chain::HttpResponse> CosignClient::post(const Peer& peer, const std::string& path, const json& body) const {
  auto url = chain::parse_http_url(peer.url);
  chain::HttpRequest req;
  req.method = "POST";
  req.target = url->target == "/" ? path : url->target + path;
  req.body = body.dump();
  req.bearer = peer.key;
  req.timeout = std::chrono::milliseconds(timeout_ms_);
  return chain::http_request(*url, req);
}

std::variant<Signature, std::string> CosignClient::ask(const Peer& peer, const std::string& path, const json& body,
                                                       const Bytes32& digest, json* refusal_body) const {
  auto res = post(peer, path, body);
  if (!res) return peer.url + ": unreachable (" + res.error().detail + ")";
  if (res->status != 200) {
    if (refusal_body) *refusal_body = json::parse(res->body, nullptr, false);
    return refusal_of(peer.url, *res);
  }
  const json answer = json::parse(res->body, nullptr, false);
  if (!answer.is_object() || !answer.contains("signature") || !answer["signature"].is_string())
    return peer.url + ": answer without a signature";
  auto sig = Signature::from_hex(answer["signature"].get<std::string>());
  if (!sig) return peer.url + ": malformed signature";
  const auto check = registry::check_quorum(digest, {*sig}, set_);
  if (check.each.front().status != registry::SignerStatus::ok) return peer.url + ": " + check.each.front().detail;
  if (*check.each.front().signer == own_) return peer.url + ": signed with the leader's own key";
  return *sig;
}

Collected CosignClient::gather(const Bytes32& digest,
                               const std::function<std::variant<Signature, std::string>(const Peer&)>& one) const {
  std::vector<std::future<std::variant<Signature, std::string>>> pending;
  for (const auto& peer : peers_) pending.push_back(std::async(std::launch::async, one, std::cref(peer)));
  Collected out;
  std::vector<Signature> all;
  for (auto& f : pending) {
    auto r = f.get();
    if (auto* s = std::get_if<Signature>(&r)) {
      all.push_back(*s);
    } else {
      out.refusals.push_back(std::get<std::string>(r));
    }
  }
  // Two co-signers configured with the same key count once.
  const auto check = registry::check_quorum(digest, all, set_);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (check.each[i].status == registry::SignerStatus::ok) {
      out.signatures.push_back(all[i]);
    } else {
      out.refusals.push_back(check.each[i].detail);
    }
  }
  return out;
}

Collected CosignClient::attestation(const json& request, const json& device_binding, const json& typed_data,
                                    const Bytes32& digest, std::optional<double> novelty) const {
  const json body = {{"episode", request},
                     {"deviceBinding", device_binding},
                     {"attestation", typed_data},
                     {"digest", digest.hex()},
                     {"novelty", novelty ? json(*novelty) : json(nullptr)}};
  return gather(digest, [&](const Peer& p) { return ask(p, "/v1/cosign/attestation", body, digest); });
}

std::uint64_t CosignClient::known_size(const Peer& peer, std::uint64_t at_most) const {
  std::lock_guard lock(mu_);
  return std::min(known_size_[peer.url], at_most);
}

void CosignClient::remember_size(const Peer& peer, std::uint64_t size) const {
  std::lock_guard lock(mu_);
  known_size_[peer.url] = size;
}

// One page [start, start + page) with the consistency proof from its end to the checkpoint's size; the
// size the co-signer then holds, or why not (`refused`: its JSON refusal).
std::variant<std::uint64_t, std::string> CosignClient::push_page(const Peer& peer, const registry::StoredCheckpoint& c,
                                                                 const json& typed_data, const registry::Registry& reg,
                                                                 std::uint64_t start, std::uint64_t page,
                                                                 json& refused) const {
  const std::uint64_t end = start + page;
  auto entries = entries_from(reg, start, end);
  if (!entries) return peer.url + ": " + entries.error().detail;
  auto proof = reg.consistency_proof(end, c.checkpoint.tree_size);
  if (!proof) return peer.url + ": " + proof.error().detail;
  json hashes = json::array();
  for (const auto& h : *proof) hashes.push_back(h.hex());
  const json body = {{"checkpoint", typed_data}, {"digest", c.digest.hex()}, {"start", start},
                     {"entries", std::move(*entries)}, {"consistency", std::move(hashes)}};
  auto res = post(peer, "/v1/cosign/entries", body);
  if (!res) return peer.url + ": unreachable (" + res.error().detail + ")";
  const json answer = json::parse(res->body, nullptr, false);
  if (res->status != 200) {
    refused = answer;
    return refusal_of(peer.url, *res);
  }
  if (!answer.is_object() || !answer.contains("holds") || !answer["holds"].is_number_unsigned() ||
      answer["holds"].get<std::uint64_t>() <= start)
    return peer.url + ": a page answered without progress";
  return std::min(answer["holds"].get<std::uint64_t>(), c.checkpoint.tree_size);
}

// The checkpoint with the entries [start, treeSize) in one body (at most a page, or a whole gap for a
// co-signer of the previous version).
std::variant<Signature, std::string> CosignClient::propose_checkpoint(const Peer& peer,
                                                                      const registry::StoredCheckpoint& c,
                                                                      const json& typed_data,
                                                                      const registry::Registry& reg,
                                                                      std::uint64_t start, json& refused) const {
  auto entries = entries_from(reg, start, c.checkpoint.tree_size);
  if (!entries) return peer.url + ": " + entries.error().detail;
  const json body = {{"checkpoint", typed_data}, {"digest", c.digest.hex()}, {"start", start},
                     {"entries", std::move(*entries)}};
  return ask(peer, "/v1/cosign/checkpoint", body, c.digest, &refused);
}

// From the size the co-signer is known to hold: a gap larger than a page goes first in pages (POST
// /v1/cosign/entries; each is proven a prefix of the checkpoint's tree there and stored), then the
// checkpoint with the rest. A refusal saying where the co-signer is (entries_missing with holds,
// too_many_entries with its limit) is followed from there, a few times at most. A catch-up longer than
// timeout_ms stops with what is stored and goes on at the next checkpoint, so one far-behind co-signer
// delays a checkpoint by that much at most.
std::variant<Signature, std::string> CosignClient::ask_checkpoint(const Peer& peer, const registry::StoredCheckpoint& c,
                                                                  const json& typed_data,
                                                                  const registry::Registry& reg) const {
  const std::uint64_t tree = c.checkpoint.tree_size;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms_);
  std::uint64_t start = known_size(peer, tree), page = page_entries_;
  bool one_body = false;  // a co-signer of the previous version: the whole gap in the checkpoint request
  for (int setbacks = 0; setbacks < 4; ++setbacks) {
    json refused;
    std::string why;
    while (!one_body && tree - start > page) {
      if (std::chrono::steady_clock::now() > deadline)
        return peer.url + ": catching up (holds " + std::to_string(start) + " of " + std::to_string(tree) +
               " entries), goes on at the next checkpoint";
      auto r = push_page(peer, c, typed_data, reg, start, page, refused);
      if (auto* holds = std::get_if<std::uint64_t>(&r)) {
        remember_size(peer, start = *holds);
        continue;
      }
      why = std::get<std::string>(r);
      one_body = no_such_endpoint(refused);
      if (!one_body) break;
    }
    if (why.empty() || one_body) {
      auto r = propose_checkpoint(peer, c, typed_data, reg, start, refused);
      if (std::holds_alternative<Signature>(r)) {
        remember_size(peer, tree);
        return r;
      }
      why = std::get<std::string>(r);
    }
    if (!resume_point(refused, start, page)) return why;
  }
  return peer.url + ": the co-signer kept moving its position";
}

Collected CosignClient::checkpoint(const registry::StoredCheckpoint& c, const eip712::Domain& domain,
                                   const registry::Registry& reg) const {
  const json typed = eip712::to_typed_data(c.checkpoint, domain);
  return gather(c.digest, [&](const Peer& p) { return ask_checkpoint(p, c, typed, reg); });
}

Result<std::vector<Signature>> CosignClient::complete(Collected collected, const OracleSigner& own,
                                                      const Bytes32& digest) const {
  if (collected.signatures.size() + 1 < set_.quorum) {
    std::string why = std::to_string(set_.quorum) + " distinct oracle signatures needed, " +
                      std::to_string(collected.signatures.size() + 1) + " available";
    for (const auto& r : collected.refusals) why += "; " + r;
    return make_error("quorum_not_met", why, "signatures");
  }
  auto mine = own.sign(digest);
  if (!mine) return mine.error();
  std::vector<Signature> out = std::move(*mine);
  for (auto& s : collected.signatures) out.push_back(s);
  return out;
}

}  // namespace han::gateway
