// Everything of the server but its sockets: the routes, authentication, rate limits, the validator pool
// and the metrics. Server::Impl adds the acceptor and the I/O threads; exchange() drives the same core
// from the raw bytes of one request without a socket (the HTTP fuzz target, tests/fuzz/fuzz_http.cpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

#include "dispatch.h"
#include "han/gateway/http/server.h"
#include "metrics.h"
#include "rate_limit.h"
#include "router.h"
#include "routes.h"
#include "work_pool.h"

namespace han::gateway::http {

struct Core {
  explicit Core(ServerDeps d);

  ServerDeps deps;
  std::function<std::uint64_t()> now;
  WorkPool pool;
  RateLimiter limiter;
  Metrics metrics;
  Router router;
  std::atomic<bool> draining{false};
  Dispatcher dispatcher;
  RouteContext route_ctx;  // the handlers keep references into it
};

/// One exchange without a socket: the answer the server would write for the first request in `raw`
/// (read_request.h's limits and refusals, then dispatch, waiting for a pooled route's worker), and the
/// bytes it used. No answer when `raw` ends before the request does (the session would wait for more).
struct Exchanged {
  std::optional<Answer> answer;
  std::size_t used = 0;
  bool keep_alive = false;
};
Exchanged exchange(Core& core, std::string_view raw);

}  // namespace han::gateway::http
