#include "han/gateway/http/server.h"

#include <chrono>
#include <mutex>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/strand.hpp>

#include "checkpoint_timer.h"
#include "dispatch.h"
#include "json_log.h"
#include "routes.h"
#include "session.h"

namespace han::gateway::http {

namespace net = boost::asio;
using net::ip::tcp;

namespace {

std::uint64_t system_seconds() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

Result<tcp::endpoint> parse_listen(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos) return make_error("config_invalid", "listen must be HOST:PORT", "server.listen");
  boost::system::error_code ec;
  const auto addr = net::ip::make_address(listen.substr(0, colon), ec);
  if (ec) return make_error("config_invalid", "not an IP address: " + listen.substr(0, colon), "server.listen");
  unsigned long port = 0;
  try {
    std::size_t used = 0;
    port = std::stoul(listen.substr(colon + 1), &used);
    if (used != listen.size() - colon - 1 || port > 65535) throw std::out_of_range("port");
  } catch (const std::exception&) {
    return make_error("config_invalid", "not a port: " + listen.substr(colon + 1), "server.listen");
  }
  return tcp::endpoint(addr, static_cast<unsigned short>(port));
}

unsigned worker_count(const ServerConfig& c) {
  if (c.validator_workers > 0) return c.validator_workers;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

struct Server::Impl {
  explicit Impl(ServerDeps d)
      : deps(std::move(d)),
        now(deps.clock ? deps.clock : std::function<std::uint64_t()>(system_seconds)),
        ioc(static_cast<int>(std::max(1u, deps.config.io_threads))),
        acceptor(ioc),
        pool(worker_count(deps.config), deps.config.queue_capacity, deps.config.queue_per_key),
        limiter(deps.config.rate_per_s, deps.config.rate_burst),
        metrics(Metrics::Probes{[this] { return pool.waiting(); }, [this] { return pool.running(); },
                                [this]() -> std::uint64_t {
                                  auto n = deps.registry->log_size();
                                  return n ? *n : 0;
                                },
                                deps.signatures_made}),
        dispatcher(router, *deps.registry, limiter, pool, metrics, draining),
        session_ctx{dispatcher, metrics, deps.config, draining, pending},
        route_ctx{deps, metrics, now, draining} {
    add_episode_routes(router, route_ctx);
    add_log_routes(router, route_ctx);
    add_ledger_routes(router, route_ctx);
    add_ops_routes(router, route_ctx);
    add_cosign_routes(router, route_ctx);
  }

  void accept() {
    acceptor.async_accept(net::make_strand(ioc), [this](boost::system::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted || !acceptor.is_open()) return;
      if (!ec) start_session(std::move(socket), session_ctx);
      accept();
    });
  }

  ServerDeps deps;
  std::function<std::uint64_t()> now;
  net::io_context ioc;
  // Sessions waiting on a worker have no I/O pending; without this the I/O threads would return early.
  net::executor_work_guard<net::io_context::executor_type> keep_running = net::make_work_guard(ioc);
  tcp::acceptor acceptor;
  WorkPool pool;
  RateLimiter limiter;
  Metrics metrics;
  Router router;
  std::atomic<bool> draining{false};
  std::atomic<long> pending{0};
  Dispatcher dispatcher;
  SessionContext session_ctx;
  RouteContext route_ctx;  // the handlers keep references into it
  std::unique_ptr<CheckpointTimer> timer;
  std::vector<std::thread> io_threads;
  std::once_flag stopped;
};

Result<std::unique_ptr<Server>> Server::start(ServerDeps deps) {
  if (!deps.registry) return make_error("invalid_argument", "the server needs a registry", "registry");
  auto endpoint = parse_listen(deps.config.listen);
  if (!endpoint) return endpoint.error();
  auto impl = std::make_unique<Impl>(std::move(deps));
  boost::system::error_code ec;
  impl->acceptor.open(endpoint->protocol(), ec);
  if (!ec) impl->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl->acceptor.bind(*endpoint, ec);
  if (!ec) impl->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) return make_error("listen_failed", "cannot listen on " + impl->deps.config.listen + ": " + ec.message(), "server.listen");
  impl->accept();
  for (unsigned i = 0; i < std::max(1u, impl->deps.config.io_threads); ++i) {
    impl->io_threads.emplace_back([io = &impl->ioc] { io->run(); });
  }
  if (impl->deps.episodes.make_checkpoint) {
    impl->timer = std::make_unique<CheckpointTimer>(*impl->deps.registry, impl->deps.episodes.make_checkpoint,
                                                    impl->deps.config.checkpoint_interval_s);
  }
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() { shutdown(); }

std::string Server::host() const { return impl_->acceptor.local_endpoint().address().to_string(); }
std::uint16_t Server::port() const { return impl_->acceptor.local_endpoint().port(); }

void Server::shutdown() {
  std::call_once(impl_->stopped, [this] {
    auto& im = *impl_;
    im.draining = true;
    net::post(im.ioc, [&im] {
      boost::system::error_code ec;
      im.acceptor.close(ec);
    });
    im.pool.drain();  // every admitted job runs to its end; its answer is posted to its session
    if (im.timer) im.timer->stop();
    // Give the answers of finished jobs time to reach their clients (bounded: a client that never
    // reads is dropped by the write deadline).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(im.deps.config.read_timeout_ms);
    while (im.pending > 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    im.ioc.stop();
    for (auto& t : im.io_threads) {
      if (t.joinable()) t.join();
    }
    log_json(spdlog::level::info, "stopped", {{"unanswered", im.pending.load()}});
  });
}

}  // namespace han::gateway::http
