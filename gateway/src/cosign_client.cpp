#include "cosign_client.h"

#include <algorithm>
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

// The leaf digests [start, end) as 0x-hex, read a bounded page at a time (the co-signer takes them in one
// body: together with start they must reach the checkpoint's size).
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

}  // namespace

CosignClient::CosignClient(registry::OracleSet set, Address own, std::vector<Peer> peers, unsigned timeout_ms)
    : set_(std::move(set)), own_(own), peers_(std::move(peers)), timeout_ms_(timeout_ms) {}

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
  return std::shared_ptr<CosignClient>(new CosignClient(std::move(set), own, std::move(peers), q.timeout_ms));
}

std::variant<Signature, std::string> CosignClient::ask(const Peer& peer, const std::string& path, const json& body,
                                                       const Bytes32& digest, json* refusal_body) const {
  auto url = chain::parse_http_url(peer.url);
  chain::HttpRequest req;
  req.method = "POST";
  req.target = url->target == "/" ? path : url->target + path;
  req.body = body.dump();
  req.bearer = peer.key;
  req.timeout = std::chrono::milliseconds(timeout_ms_);
  auto res = chain::http_request(*url, req);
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

// The entries from the size the co-signer is known to hold; when it holds fewer (a restart, a new node)
// it answers entries_missing with its size and is asked once more from there.
std::variant<Signature, std::string> CosignClient::ask_checkpoint(const Peer& peer, const registry::StoredCheckpoint& c,
                                                                  const json& typed_data,
                                                                  const registry::Registry& reg) const {
  std::uint64_t start = 0;
  {
    std::lock_guard lock(mu_);
    start = std::min(known_size_[peer.url], c.checkpoint.tree_size);
  }
  std::variant<Signature, std::string> r = std::string();
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto entries = entries_from(reg, start, c.checkpoint.tree_size);
    if (!entries) return peer.url + ": " + entries.error().detail;
    const json body = {{"checkpoint", typed_data}, {"digest", c.digest.hex()}, {"start", start},
                       {"entries", std::move(*entries)}};
    json refused;
    r = ask(peer, "/v1/cosign/checkpoint", body, c.digest, &refused);
    if (std::holds_alternative<Signature>(r)) {
      std::lock_guard lock(mu_);
      known_size_[peer.url] = c.checkpoint.tree_size;
      return r;
    }
    const bool missing = refused.is_object() && refused.value("error", "") == "entries_missing" &&
                         refused.contains("holds") && refused["holds"].is_number_unsigned();
    if (!missing || refused["holds"].get<std::uint64_t>() >= start) return r;
    start = refused["holds"].get<std::uint64_t>();
  }
  return r;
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
