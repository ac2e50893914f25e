// Episode work and checkpoints: the HTTP side of the Pipeline (EpisodeBackend). Submissions and dry runs
// go to the validator pool; the body is parsed there too, so a large motion never stalls an I/O thread.
#include "body.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

using registry::Role;

Answer not_ready(const char* what) {
  Answer a = error_answer(503, "not_ready", std::string(what) + " is not available on this gateway");
  a.retry_after_s = 5;
  return a;
}

Handler with_body(const std::function<Answer(const nlohmann::json&)>& fn, const char* what, Metrics* metrics) {
  return [fn, what, metrics](const Request& req) {
    if (!fn) return not_ready(what);
    auto body = json_object_body(req);
    if (auto* a = refusal(body)) return *a;
    Answer a = fn(std::get<nlohmann::json>(body));
    if (metrics) metrics->episode(a.status, a.body);
    return a;
  };
}

}  // namespace

void add_episode_routes(Router& router, const RouteContext& ctx) {
  const EpisodeBackend& be = ctx.deps.episodes;
  router.add({"POST", "/v1/episodes", {Role::ingest}, true, false, with_body(be.submit_episode, "submission", &ctx.metrics)});
  router.add({"POST", "/v1/validate", {Role::ingest, Role::auditor}, true, false,
              with_body(be.validate_episode, "validation", nullptr)});
  router.add({"GET", "/v1/attestations/{hash}", {}, false, false, [&be](const Request& r) {
                return be.attestation ? be.attestation(r.params.at("hash")) : not_ready("the attestation store");
              }});
  router.add({"GET", "/v1/log/checkpoint", {}, false, false, [&be](const Request&) {
                return be.latest_checkpoint ? be.latest_checkpoint() : not_ready("the checkpoint store");
              }});
  // Pooled: with a quorum, signing waits on the co-signers (up to quorum.timeout_ms), never on an I/O thread.
  router.add({"POST", "/v1/log/checkpoint", {Role::admin}, true, false, [&be](const Request&) {
                return be.make_checkpoint ? be.make_checkpoint() : not_ready("checkpoint signing");
              }});
}

}  // namespace han::gateway::http
