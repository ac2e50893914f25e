// The co-signer's internal endpoints (docs/chain.md "Quorum"): its leader, holding an `ingest` API key of
// this node, proposes attestations and checkpoints (a large gap of log entries in pages first); the
// Pipeline decides. On the validator pool: an attestation re-runs the gate, a page is hashed and fsync-ed.
#include "body.h"
#include "han/gateway/http/json_log.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

using Proposed = std::function<void(const nlohmann::json& body, const Answer& answer)>;

Handler proposal(const std::function<Answer(const nlohmann::json&)>& fn, const Proposed& after = {}) {
  return [fn, after](const Request& req) {
    if (!fn) {
      Answer a = error_answer(503, "not_ready", "this gateway is not a co-signer (hanctl serve --cosigner)");
      a.retry_after_s = 5;
      return a;
    }
    auto body = json_object_body(req);
    if (auto* a = refusal(body)) return *a;
    const auto& proposed = std::get<nlohmann::json>(body);
    Answer a = fn(proposed);
    if (after) after(proposed, a);
    return a;
  };
}

// Every page accepted, with the checkpoint it was proven under (no entries, no key): leaves appended
// under a rogue leader key can be traced to the checkpoint and the time (docs/chain.md "Quorum").
void log_page(const nlohmann::json& body, const Answer& a) {
  if (a.status != 200) return;
  const auto field = [](const nlohmann::json& j, const char* key) { return j.contains(key) ? j[key] : nlohmann::json(); };
  const auto& entries = field(body, "entries");
  log_json(spdlog::level::info, "cosign_page",
           {{"start", field(body, "start")}, {"count", entries.is_array() ? entries.size() : 0},
            {"digest", field(body, "digest")}, {"treeSize", field(a.body, "treeSize")}, {"holds", field(a.body, "holds")}});
}

// On the validator pool, which bounds what one key may queue. Not rate-limited per key: the leader's one
// key carries every episode of all its clients (each already limited at the leader) and the pages of a
// catch-up, so a per-key bucket sized for one client would refuse the leader's own throughput.
Route cosign_route(std::string pattern, Handler handle) {
  Route r{"POST", std::move(pattern), {registry::Role::ingest}, true, false, std::move(handle)};
  r.rate_limited = false;
  return r;
}

}  // namespace

void add_cosign_routes(Router& router, const RouteContext& ctx) {
  const EpisodeBackend& be = ctx.deps.episodes;
  router.add(cosign_route("/v1/cosign/attestation", proposal(be.cosign_attestation)));
  router.add(cosign_route("/v1/cosign/checkpoint", proposal(be.cosign_checkpoint)));
  // A page of a checkpoint's entries (hashing and an fsync): on the pool like the checkpoint itself.
  router.add(cosign_route("/v1/cosign/entries", proposal(be.cosign_entries, log_page)));
}

}  // namespace han::gateway::http
