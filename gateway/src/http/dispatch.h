// From a parsed request to an answer: route, authenticate, rate-limit, then run inline (reads) or on
// the validator pool (episode work). Every refusal is an Answer `{error, detail, field}`.
#pragma once

#include <atomic>
#include <functional>

#include "han/registry/registry.h"
#include "metrics.h"
#include "rate_limit.h"
#include "router.h"
#include "work_pool.h"

namespace han::gateway::http {

class Dispatcher {
 public:
  using Done = std::function<void(Answer, const Route*)>;

  Dispatcher(const Router& router, const registry::Registry& registry, RateLimiter& limiter, WorkPool& pool,
             Metrics& metrics, const std::atomic<bool>& draining)
      : router_(router), registry_(registry), limiter_(limiter), pool_(pool), metrics_(metrics), draining_(draining) {}

  /// Calls `done` exactly once: on this thread, or on a worker for pooled routes.
  void dispatch(Request req, Done done);

  /// Route, authorize and take the key's rate-limit token (`req` without its body: the session asks before
  /// it reads one): the route and `req` filled (params, role, client id), or the 401/403/404/405/429 answer
  /// (with the route when known).
  struct Admitted {
    const Route* route = nullptr;
    std::optional<Answer> refusal;
  };
  Admitted admit(Request& req);
  /// dispatch() after admit() let `req` through `route`: run inline or on the pool.
  void run_admitted(const Route& route, Request req, Done done);

 private:
  std::optional<Answer> authorize(const Route& route, Request& req) const;
  std::optional<Answer> rate_limit(const Route& route, const Request& req);
  std::optional<Answer> refuse(int status, const std::string& reason, const std::string& detail, unsigned retry_s);
  Answer run(const Route& route, const Request& req) const;

  const Router& router_;
  const registry::Registry& registry_;
  RateLimiter& limiter_;
  WorkPool& pool_;
  Metrics& metrics_;
  const std::atomic<bool>& draining_;
};

}  // namespace han::gateway::http
