#include "dispatch.h"

#include <algorithm>
#include <chrono>

#include "han/eip712/hash.h"
#include "han/gateway/http/json_log.h"

namespace han::gateway::http {

namespace {

// "Bearer" in any case (an auth scheme is case-insensitive, RFC 9110 §11.1), one or more spaces, the key.
std::optional<std::string_view> bearer_token(std::string_view header) {
  constexpr std::string_view kScheme = "bearer";
  if (header.size() <= kScheme.size() || header[kScheme.size()] != ' ') return std::nullopt;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {
    const char c = header[i];
    if ((c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c) != kScheme[i]) return std::nullopt;
  }
  const std::size_t key = header.find_first_not_of(' ', kScheme.size());
  if (key == std::string_view::npos) return std::nullopt;
  return header.substr(key);
}

// A stable, non-reversible id for a key: the rate limiter and the queues count by it, logs may show it.
std::string client_id_of(std::string_view secret) {
  const auto h = sha256(ByteView(reinterpret_cast<const std::uint8_t*>(secret.data()), secret.size()));
  return h.hex().substr(2, 16);
}

bool role_allowed(const Route& route, registry::Role role) {
  return role == registry::Role::admin || std::find(route.roles.begin(), route.roles.end(), role) != route.roles.end();
}

}  // namespace

std::optional<Answer> Dispatcher::authorize(const Route& route, Request& req) const {
  if (route.roles.empty()) return std::nullopt;
  const auto token = bearer_token(req.authorization);
  if (!token) {
    return error_answer(401, "unauthorized", "this endpoint needs an API key: Authorization: Bearer <key>",
                        "Authorization");
  }
  auto role = registry_.authenticate(*token);
  if (!role) return error_answer(401, "unauthorized", "unknown or revoked API key", "Authorization");
  req.role = *role;
  req.client_id = client_id_of(*token);
  if (!role_allowed(route, *role)) {
    std::string need;
    for (auto r : route.roles) need += (need.empty() ? "" : " or ") + std::string(registry::role_name(r));
    return error_answer(403, "forbidden", "this endpoint needs the role " + need + ", the key has " +
                                              std::string(registry::role_name(*role)), "Authorization");
  }
  return std::nullopt;
}

std::optional<Answer> Dispatcher::refuse(int status, const std::string& reason, const std::string& detail,
                                         unsigned retry_s) {
  metrics_.refusal(reason);
  Answer a = error_answer(status, reason, detail);
  a.retry_after_s = retry_s;
  return a;
}

Answer Dispatcher::run(const Route& route, const Request& req) const {
  try {
    return route.handle(req);
  } catch (const std::exception& e) {
    // A handler bug must not kill the server or leak internals to the client.
    log_json(spdlog::level::err, "handler_exception", {{"route", route.pattern}, {"what", e.what()}});
    return error_answer(500, "internal_error", "the request could not be completed");
  }
}

// In admission, before the body is read: a key over its rate costs the server a header, not a body.
std::optional<Answer> Dispatcher::rate_limit(const Route& route, const Request& req) {
  if (req.client_id.empty() || !route.rate_limited) return std::nullopt;  // public: no key to count by
  const auto wait = limiter_.take(req.client_id);
  if (!wait) return std::nullopt;
  return refuse(429, "rate_limited", "too many requests for this API key", *wait);
}

Dispatcher::Admitted Dispatcher::admit(Request& req) {
  auto matched = router_.match(req);
  if (auto* a = std::get_if<Answer>(&matched)) return {nullptr, std::move(*a)};
  const Route* route = std::get<const Route*>(matched);
  if (auto refusal = authorize(*route, req)) return {route, std::move(refusal)};
  return {route, rate_limit(*route, req)};
}

void Dispatcher::dispatch(Request req, Done done) {
  Admitted admitted = admit(req);
  if (admitted.refusal) return done(std::move(*admitted.refusal), admitted.route);
  run_admitted(*admitted.route, std::move(req), std::move(done));
}

void Dispatcher::run_admitted(const Route& route, Request req, Done done) {
  if (!route.pooled) return done(run(route, req), &route);
  if (draining_) return done(*refuse(503, "shutting_down", "the gateway is shutting down", 5), &route);

  auto job = [this, &route, req, done]() {
    const auto t0 = std::chrono::steady_clock::now();
    Answer a = run(route, req);
    metrics_.validator_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    done(std::move(a), &route);
  };
  switch (pool_.try_submit(req.client_id, std::move(job))) {
    case WorkPool::Admit::ok: return;
    case WorkPool::Admit::client_full:
      return done(*refuse(429, "client_queue_full", "this API key has the most validation jobs it may queue", 1), &route);
    case WorkPool::Admit::queue_full:
      return done(*refuse(503, "queue_full", "every validator worker is busy and the queue is full", 1), &route);
    case WorkPool::Admit::stopping:
      return done(*refuse(503, "shutting_down", "the gateway is shutting down", 5), &route);
  }
}

}  // namespace han::gateway::http
