#include "han/eip712/json_strict.h"
#include "cosign_client.h"

#include <algorithm>
#include <chrono>
#include <future>

#include "han/chain/http_client.h"
#include "han/gateway/signer.h"

namespace han::gateway {

namespace {

using nlohmann::json;

// A co-signer's answer is input like any other: every field is type-checked, so a malformed or hostile
// refusal is reported as one and never throws (an exception here would leave the checkpoint timer).
std::string string_of(const json& j, const char* key) {
  if (!j.is_object()) return {};
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::optional<std::uint64_t> number_of(const json& j, const char* key) {
  if (!j.is_object()) return std::nullopt;
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_unsigned()) return std::nullopt;
  return it->get<std::uint64_t>();
}

// A co-signer's refusal text goes into the leader's 503 detail, to its clients and their logs: a broken or
// hostile co-signer must not make that megabytes, nor carry control characters to a terminal.
constexpr std::size_t kRefusalChars = 200;       // bytes kept of each string copied from a refusal
constexpr std::size_t kRefusalDifferences = 16;  // more than a MotionAttestation has fields

bool is_control(unsigned char c, unsigned char next) {
  return c < 0x20 || c == 0x7f || (c == 0xc2 && next >= 0x80 && next <= 0x9f);  // C0, DEL, C1 (U+0080–U+009F)
}

// At most kRefusalChars bytes of `s` (valid UTF-8: nlohmann's parser checks it, the dump replaces), cut
// before a character, not inside one; control characters as '?'.
std::string bounded(const std::string& s) {
  std::size_t end = std::min(s.size(), kRefusalChars);
  while (end > 0 && end < s.size() && (static_cast<unsigned char>(s[end]) & 0xc0) == 0x80) --end;
  std::string out;
  for (std::size_t i = 0; i < end; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    const auto next = i + 1 < end ? static_cast<unsigned char>(s[i + 1]) : 0;
    if (!is_control(c, next)) {
      out += s[i];
    } else {
      out += '?';
      if (c == 0xc2) ++i;
    }
  }
  return end < s.size() ? out + "..." : out;
}

std::string bounded_string_of(const json& j, const char* key) { return bounded(string_of(j, key)); }

std::string dump_of(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? "null" : bounded(it->dump(-1, ' ', false, json::error_handler_t::replace));
}

std::string difference_text(const json& d) {
  if (!d.is_object()) return "";
  return " (" + bounded_string_of(d, "field") + ": leader " + dump_of(d, "leader") + ", co-signer " +
         dump_of(d, "cosigner") + ")";
}

std::string differences_text(const json& diffs) {
  std::string text;
  for (std::size_t i = 0; i < std::min(diffs.size(), kRefusalDifferences); ++i) text += difference_text(diffs[i]);
  if (diffs.size() > kRefusalDifferences)
    text += " (and " + std::to_string(diffs.size() - kRefusalDifferences) + " more differences)";
  return text;
}

std::string refusal_of(const std::string& url, const chain::HttpResponse& res) {
  const json body = eip712::parse_peer_json(res.body);
  const std::string code = bounded_string_of(body, "error");
  if (code.empty()) return url + ": HTTP " + std::to_string(res.status);
  std::string text = url + ": " + code;
  if (const auto diffs = body.find("differences"); diffs != body.end() && diffs->is_array()) {
    text += differences_text(*diffs);
  } else if (const std::string detail = bounded_string_of(body, "detail"); !detail.empty()) {
    text += " (" + detail + ")";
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
std::optional<std::uint64_t> refusal_number(const json& refused, const std::string& code, const char* key) {
  if (string_of(refused, "error") != code) return std::nullopt;
  return number_of(refused, key);
}

// A refusal that says where to go on from: a co-signer holding fewer leaves than `start` (a restart, a new
// node, a lost disk), taking smaller pages than `page`, or whose body limit (server.max_body_bytes, not
// said in a 413 body_too_large) the page passed: halved until one fits. False: nothing to go on with.
bool resume_point(const json& refused, std::uint64_t& start, std::uint64_t& page) {
  if (auto holds = refusal_number(refused, "entries_missing", "holds"); holds && *holds < start) {
    start = *holds;
    return true;
  }
  if (auto limit = refusal_number(refused, "too_many_entries", "limit"); limit && *limit >= 1 && *limit < page) {
    page = *limit;
    return true;
  }
  if (string_of(refused, "error") == "body_too_large" && page > 1) {
    page /= 2;
    return true;
  }
  return false;
}

// The router of a co-signer of the previous version, which has no /v1/cosign/entries.
bool no_such_endpoint(const json& refused) { return string_of(refused, "error") == "not_found"; }

// Past quorum.timeout_ms: this co-signer counts as a refusal; what it stored stays, the next checkpoint
// goes on from there.
std::string catching_up(const std::string& url, std::uint64_t holds, std::uint64_t tree, const std::string& last) {
  std::string text = url + ": catching up (holds " + std::to_string(holds) + " of " + std::to_string(tree) +
                     " entries, quorum.timeout_ms passed), goes on at the next checkpoint";
  return last.empty() ? text : text + "; last: " + last;
}

// One co-signer's answer; an exception (a bug, no memory) is its refusal, never the caller's.
std::variant<Signature, std::string> answer_of(std::future<std::variant<Signature, std::string>>& f,
                                               const std::string& url) {
  try {
    return f.get();
  } catch (const std::exception& e) {
    return url + ": failed (" + e.what() + ")";
  }
}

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

// Bounded by what is left until `deadline` (never more than timeout_ms), so that a co-signer's every
// request together, pages, checkpoint and setbacks, takes timeout_ms at most.
Result<chain::HttpResponse> CosignClient::post(const Peer& peer, const std::string& path, const json& body,
                                               Deadline deadline) const {
  // Rounded up: a request cut at the deadline is seen past it (a catch-up, not an unreachable co-signer).
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return make_error("http_unreachable", "quorum.timeout_ms passed", "url");
  auto url = chain::parse_http_url(peer.url);
  chain::HttpRequest req;
  req.method = "POST";
  req.target = url->target == "/" ? path : url->target + path;
  req.body = body.dump();
  req.bearer = peer.key;
  req.timeout = std::min(std::chrono::milliseconds(timeout_ms_), left);
  return chain::http_request(*url, req);
}

std::variant<Signature, std::string> CosignClient::ask(const Peer& peer, const std::string& path, const json& body,
                                                       const Bytes32& digest, Deadline deadline,
                                                       json* refusal_body) const {
  auto res = post(peer, path, body, deadline);
  if (!res) return peer.url + ": unreachable (" + res.error().detail + ")";
  if (res->status != 200) {
    if (refusal_body) *refusal_body = eip712::parse_peer_json(res->body);
    return refusal_of(peer.url, *res);
  }
  const json answer = eip712::parse_peer_json(res->body);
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
  for (std::size_t i = 0; i < pending.size(); ++i) {
    auto r = answer_of(pending[i], peers_[i].url);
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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms_);
  return gather(digest, [&](const Peer& p) { return ask(p, "/v1/cosign/attestation", body, digest, deadline); });
}

// Where one co-signer's catch-up stands during one checkpoint request.
struct CosignClient::CatchUp {
  std::uint64_t start;         ///< the leaves it holds
  std::uint64_t page;          ///< entries per request it takes
  Deadline deadline;  ///< timeout_ms after the first request
  bool one_body = false;       ///< a co-signer of the previous version: the rest in the checkpoint request
};

CosignClient::Known CosignClient::known(const Peer& peer, std::uint64_t tree) const {
  std::lock_guard lock(mu_);
  Known k = known_[peer.url];
  return {std::min(k.size, tree), k.page == 0 ? page_entries_ : k.page};
}

void CosignClient::remember(const Peer& peer, std::uint64_t size, std::uint64_t page) const {
  std::lock_guard lock(mu_);
  known_[peer.url] = {size, page};
}

// One page [start, start + page) with the consistency proof from its end to the checkpoint's size; the
// size the co-signer then holds, or why not (`refused`: its JSON refusal).
std::variant<std::uint64_t, std::string> CosignClient::push_page(const Peer& peer, const registry::StoredCheckpoint& c,
                                                                 const json& typed_data, const registry::Registry& reg,
                                                                 const CatchUp& at, json& refused) const {
  const std::uint64_t end = at.start + at.page;
  auto entries = entries_from(reg, at.start, end);
  if (!entries) return peer.url + ": " + entries.error().detail;
  auto proof = reg.consistency_proof(end, c.checkpoint.tree_size);
  if (!proof) return peer.url + ": " + proof.error().detail;
  json hashes = json::array();
  for (const auto& h : *proof) hashes.push_back(h.hex());
  const json body = {{"checkpoint", typed_data}, {"digest", c.digest.hex()}, {"start", at.start},
                     {"entries", std::move(*entries)}, {"consistency", std::move(hashes)}};
  auto res = post(peer, "/v1/cosign/entries", body, at.deadline);
  if (!res) return peer.url + ": unreachable (" + res.error().detail + ")";
  const json answer = eip712::parse_peer_json(res->body);
  if (res->status != 200) {
    refused = answer;
    return refusal_of(peer.url, *res);
  }
  const auto holds = number_of(answer, "holds");
  if (!holds || *holds <= at.start) return peer.url + ": a page answered without progress";
  return std::min(*holds, c.checkpoint.tree_size);
}

// The pages before the checkpoint request, from where the co-signer is: "" once the rest fits one request
// (or goes in one body to a co-signer of the previous version), else why not.
std::string CosignClient::push_pages(const Peer& peer, const registry::StoredCheckpoint& c, const json& typed_data,
                                     const registry::Registry& reg, CatchUp& at, json& refused) const {
  const std::uint64_t tree = c.checkpoint.tree_size;
  while (!at.one_body && tree - at.start > at.page) {
    if (std::chrono::steady_clock::now() >= at.deadline) return catching_up(peer.url, at.start, tree, "");
    auto r = push_page(peer, c, typed_data, reg, at, refused);
    if (auto* holds = std::get_if<std::uint64_t>(&r)) {
      remember(peer, at.start = *holds, at.page);
      continue;
    }
    if (!no_such_endpoint(refused)) return std::get<std::string>(r);
    at.one_body = true;
  }
  return "";
}

// The checkpoint with the entries [start, treeSize) in one body: at most a page, or for a co-signer of
// the previous version the whole gap, as it takes nothing else, but never more than one log read
// (kMaxLogEntries): a co-signer (or a proxy) answering 404 must not make the leader build the whole log.
std::variant<Signature, std::string> CosignClient::propose_checkpoint(const Peer& peer,
                                                                      const registry::StoredCheckpoint& c,
                                                                      const json& typed_data,
                                                                      const registry::Registry& reg,
                                                                      const CatchUp& at, json& refused) const {
  const std::uint64_t gap = c.checkpoint.tree_size - at.start;
  if (gap > registry::kMaxLogEntries)
    return peer.url + ": no /v1/cosign/entries (a co-signer of the previous version) and " + std::to_string(gap) +
           " entries behind, more than one body carries (" + std::to_string(registry::kMaxLogEntries) +
           "): upgrade it to catch up";
  auto entries = entries_from(reg, at.start, c.checkpoint.tree_size);
  if (!entries) return peer.url + ": " + entries.error().detail;
  const json body = {{"checkpoint", typed_data}, {"digest", c.digest.hex()}, {"start", at.start},
                     {"entries", std::move(*entries)}};
  return ask(peer, "/v1/cosign/checkpoint", body, c.digest, at.deadline, &refused);
}

// From the size the co-signer is known to hold: a gap larger than a page goes first in pages (POST
// /v1/cosign/entries; each is proven a prefix of the checkpoint's tree there and stored), then the
// checkpoint with the rest. A refusal saying where the co-signer is (entries_missing with holds,
// too_many_entries with its limit, body_too_large) is followed from there, a few times at most. Every
// request, page, checkpoint and setback, fits in timeout_ms from the first: past it the co-signer counts
// as a refusal with what it stored kept, so one far-behind or slow co-signer delays a checkpoint by that
// much at most.
std::variant<Signature, std::string> CosignClient::ask_checkpoint(const Peer& peer, const registry::StoredCheckpoint& c,
                                                                  const json& typed_data,
                                                                  const registry::Registry& reg) const {
  const std::uint64_t tree = c.checkpoint.tree_size;
  const Known k = known(peer, tree);
  CatchUp at{k.size, k.page, std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms_)};
  for (int setbacks = 0; setbacks < 4; ++setbacks) {
    json refused;
    std::string why = push_pages(peer, c, typed_data, reg, at, refused);
    if (why.empty()) {
      if (std::chrono::steady_clock::now() >= at.deadline) return catching_up(peer.url, at.start, tree, "");
      auto r = propose_checkpoint(peer, c, typed_data, reg, at, refused);
      if (std::holds_alternative<Signature>(r)) {
        remember(peer, tree, at.page);
        return r;
      }
      why = std::get<std::string>(r);
    }
    if (std::chrono::steady_clock::now() >= at.deadline) return catching_up(peer.url, at.start, tree, why);
    if (!resume_point(refused, at.start, at.page)) return why;
    remember(peer, at.start, at.page);  // a smaller page stays this co-signer's until a restart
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
