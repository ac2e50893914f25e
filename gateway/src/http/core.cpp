#include "core.h"

#include <chrono>
#include <algorithm>
#include <future>
#include <thread>

#include "read_request.h"

namespace han::gateway::http {

namespace {

std::uint64_t system_seconds() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

unsigned worker_count(const ServerConfig& c) {
  if (c.validator_workers > 0) return c.validator_workers;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

Core::Core(ServerDeps d)
    : deps(std::move(d)),
      now(deps.clock ? deps.clock : std::function<std::uint64_t()>(system_seconds)),
      pool(worker_count(deps.config), deps.config.queue_capacity, deps.config.queue_per_key),
      limiter(deps.config.rate_per_s, deps.config.rate_burst),
      metrics(Metrics::Probes{[this] { return pool.waiting(); }, [this] { return pool.running(); },
                              [this]() -> std::uint64_t {
                                auto n = deps.registry->log_size();
                                return n ? *n : 0;
                              },
                              deps.signatures_made}),
      dispatcher(router, *deps.registry, limiter, pool, metrics, draining),
      route_ctx{deps, metrics, now, draining} {
  add_episode_routes(router, route_ctx);
  add_log_routes(router, route_ctx);
  add_ledger_routes(router, route_ctx);
  add_ops_routes(router, route_ctx);
  add_cosign_routes(router, route_ctx);
}

Exchanged exchange(Core& core, std::string_view raw) {
  ReadBytes read = read_request_bytes(raw, core.deps.config);
  Exchanged out{std::nullopt, read.used, read.keep_alive};
  if (auto* refused = std::get_if<Answer>(&read.got)) {
    out.answer = std::move(*refused);
    out.keep_alive = false;  // the rest of the bytes are not HTTP
  }
  auto* req = std::get_if<Request>(&read.got);
  if (!req) return out;
  std::promise<Answer> answered;
  auto future = answered.get_future();
  core.dispatcher.dispatch(std::move(*req), [&answered](Answer a, const Route*) { answered.set_value(std::move(a)); });
  out.answer = future.get();
  return out;
}

}  // namespace han::gateway::http
