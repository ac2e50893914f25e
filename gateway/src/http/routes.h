// The SPEC §9 endpoints, one file per group; each adds its routes to the router.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "han/gateway/http/server.h"
#include "metrics.h"
#include "router.h"

namespace han::gateway::http {

struct RouteContext {
  const ServerDeps& deps;
  Metrics& metrics;
  std::function<std::uint64_t()> now;  ///< Unix seconds
  const std::atomic<bool>& draining;
};

void add_episode_routes(Router& router, const RouteContext& ctx);  ///< episodes, validate, attestations, checkpoints
void add_log_routes(Router& router, const RouteContext& ctx);      ///< entries, inclusion and consistency proofs
void add_ledger_routes(Router& router, const RouteContext& ctx);   ///< devices, veHAN, credits, eligibility, claims
void add_ops_routes(Router& router, const RouteContext& ctx);      ///< validator, healthz, metrics
void add_cosign_routes(Router& router, const RouteContext& ctx);   ///< a leader's proposals to a co-signer

}  // namespace han::gateway::http
