// Operations: the validator's identity (so an auditor can re-run the gate), liveness, Prometheus text.
#include "han/eip712/oracle_types.h"
#include "routes.h"

namespace han::gateway::http {

void add_ops_routes(Router& router, const RouteContext& ctx) {
  const ServerDeps& deps = ctx.deps;
  router.add({"GET", "/v1/validator", {}, false, false, [&deps](const Request&) {
                if (!deps.gate) return error_answer(503, "not_ready", "no validator is loaded");
                return Answer{200, validator::to_json(deps.gate->validator_id()), {}};
              }});
  router.add({"GET", "/healthz", {}, false, false, [&ctx](const Request&) {
                auto size = ctx.deps.registry->log_size();
                const bool up = size.ok() && !ctx.draining;
                return Answer{up ? 200 : 503,
                              {{"status", ctx.draining ? "draining" : (size ? "ok" : "db_unavailable")},
                               {"logSize", size ? *size : 0}, {"oracle", ctx.deps.oracle_address},
                               // the domain every signature is made under: clients sign bindings with it
                               {"domain", eip712::domain_json(ctx.deps.registry->config().domain)}},
                              {}};
              }});
  router.add({"GET", "/metrics", {}, false, true, [&ctx](const Request&) {
                return Answer{200, ctx.metrics.text(), {}};
              }});
}

}  // namespace han::gateway::http
