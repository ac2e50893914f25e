// The co-signer's internal endpoints (docs/chain.md "Quorum"): its leader, holding an `ingest` API key of
// this node, proposes attestations and checkpoints (a large gap of log entries in pages first); the
// Pipeline decides. On the validator pool: an attestation re-runs the gate, a page is hashed and fsync-ed.
#include "body.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

Handler proposal(const std::function<Answer(const nlohmann::json&)>& fn) {
  return [fn](const Request& req) {
    if (!fn) {
      Answer a = error_answer(503, "not_ready", "this gateway is not a co-signer (hanctl serve --cosigner)");
      a.retry_after_s = 5;
      return a;
    }
    auto body = json_object_body(req);
    if (auto* a = refusal(body)) return *a;
    return fn(std::get<nlohmann::json>(body));
  };
}

}  // namespace

void add_cosign_routes(Router& router, const RouteContext& ctx) {
  const EpisodeBackend& be = ctx.deps.episodes;
  router.add({"POST", "/v1/cosign/attestation", {registry::Role::ingest}, true, false, proposal(be.cosign_attestation)});
  router.add({"POST", "/v1/cosign/checkpoint", {registry::Role::ingest}, true, false, proposal(be.cosign_checkpoint)});
  // A page of a checkpoint's entries (hashing and an fsync): on the pool like the checkpoint itself.
  router.add({"POST", "/v1/cosign/entries", {registry::Role::ingest}, true, false, proposal(be.cosign_entries)});
}

}  // namespace han::gateway::http
