#include "han/gateway/http/server.h"

#include <chrono>
#include <mutex>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/strand.hpp>

#include "checkpoint_timer.h"
#include "core.h"
#include "han/gateway/http/json_log.h"
#include "session.h"

namespace han::gateway::http {

namespace net = boost::asio;
using net::ip::tcp;

namespace {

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

}  // namespace

struct Server::Impl {
  explicit Impl(ServerDeps d)
      : core(std::move(d)),
        ioc(static_cast<int>(std::max(1u, core.deps.config.io_threads))),
        accept_strand(net::make_strand(ioc)),
        acceptor(accept_strand),
        session_ctx{core.dispatcher, core.metrics, core.deps.config, core.draining, pending, connections, addresses} {}

  // One accept at a time, on the acceptor's strand of this io_context (the handlers never run at once).
  void accept() {
    acceptor.async_accept(net::make_strand(ioc), [this](boost::system::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted || !acceptor.is_open()) return;
      if (ec) return accept_failed(ec);
      const auto& cfg = core.deps.config;
      boost::system::error_code peer_ec;
      const auto peer = socket.remote_endpoint(peer_ec);  // fails only when the client is already gone
      if (connections >= static_cast<long>(cfg.max_connections)) {
        refuse_connection(std::move(socket), kAllTaken, "too_many_connections",
                          {{"max_connections", cfg.max_connections}});
      } else if (!peer_ec && !addresses.try_add(peer.address(), cfg.max_connections_per_ip)) {
        refuse_connection(std::move(socket), kAddressFull, "too_many_connections_per_ip",
                          {{"max_connections_per_ip", cfg.max_connections_per_ip}, {"remote", peer.address().to_string()}});
      } else {
        if (refused_in_burst > 0) {
          log_json(spdlog::level::info, "connection_limit_cleared", {{"refused", refused_in_burst}});
          refused_in_burst = 0;
        }
        start_session(std::move(socket), session_ctx, peer_ec ? std::nullopt : std::optional(peer.address()));
      }
      accept();
    });
  }

  // Out of descriptors or buffers (EMFILE, ENFILE, ENOBUFS, ...): the pending connection stays queued, so
  // accepting again at once would spin; wait a little, logging the first failure of each second.
  void accept_failed(const boost::system::error_code& ec) {
    ++accept_failures;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_accept_log >= std::chrono::seconds(1)) {
      log_json(spdlog::level::warn, "accept_failed", {{"error", ec.message()}, {"failures", accept_failures}});
      last_accept_log = now;
      accept_failures = 0;
    }
    retry.expires_after(kAcceptRetry);
    retry.async_wait([this](boost::system::error_code wait_ec) {
      if (!wait_ec && acceptor.is_open()) accept();
    });
  }

  // A whole HTTP answer to a connection refused before a byte is read: `status` with {error, detail}.
  static std::string refusal_bytes(const char* status, const char* error, const char* detail) {
    const std::string body = std::string(R"({"error":")") + error + R"(","detail":")" + detail + R"(","field":""})";
    return std::string("HTTP/1.1 ") + status + "\r\nServer: han-gateway\r\nContent-Type: application/json\r\n"
           "Retry-After: 1\r\nConnection: close\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }
  // Beyond max_connections: 503; beyond max_connections_per_ip for the client's address: 429 (one address
  // cannot take every slot). At once, without reading the request, then close. Logged once a burst.
  inline static const std::string kAllTaken = refusal_bytes(
      "503 Service Unavailable", "too_many_connections", "the gateway has the most connections it may hold open");
  inline static const std::string kAddressFull = refusal_bytes(
      "429 Too Many Requests", "too_many_connections_per_ip",
      "this client address has the most connections the gateway holds open for one address");

  void refuse_connection(tcp::socket socket, const std::string& answer, const char* reason, nlohmann::json log) {
    core.metrics.refusal(reason);
    if (refused_in_burst++ == 0) {
      log["reason"] = reason;
      log_json(spdlog::level::warn, "connection_limit", std::move(log));
    }
    boost::system::error_code ec;
    socket.non_blocking(true, ec);
    if (!ec) socket.write_some(net::buffer(answer), ec);  // a fresh socket's send buffer holds it
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
  }

  static constexpr std::chrono::milliseconds kAcceptRetry{50};

  // Before the io_context: sessions still queued in it when it is destroyed release their counts here.
  std::atomic<long> pending{0};
  std::atomic<long> connections{0};
  AddressCounts addresses;
  Core core;
  net::io_context ioc;
  // Sessions waiting on a worker have no I/O pending; without this the I/O threads would return early.
  net::executor_work_guard<net::io_context::executor_type> keep_running = net::make_work_guard(ioc);
  // The acceptor, its retry timer and their close run on one strand (shutdown() posts there too).
  net::strand<net::io_context::executor_type> accept_strand;
  tcp::acceptor acceptor;
  net::steady_timer retry{accept_strand};  ///< re-arms the accept after a failure
  std::uint64_t refused_in_burst = 0;  ///< connections refused since the last one admitted
  std::uint64_t accept_failures = 0;   ///< since the last accept_failed line
  std::chrono::steady_clock::time_point last_accept_log{};
  SessionContext session_ctx;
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
  if (ec) return make_error("listen_failed", "cannot listen on " + impl->core.deps.config.listen + ": " + ec.message(), "server.listen");
  impl->accept();
  for (unsigned i = 0; i < std::max(1u, impl->core.deps.config.io_threads); ++i) {
    impl->io_threads.emplace_back([io = &impl->ioc] { io->run(); });
  }
  if (impl->core.deps.episodes.make_checkpoint) {
    impl->timer = std::make_unique<CheckpointTimer>(*impl->core.deps.registry, impl->core.deps.episodes.make_checkpoint,
                                                    impl->core.deps.config.checkpoint_interval_s);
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
    im.core.draining = true;
    net::post(im.accept_strand, [&im] {
      boost::system::error_code ec;
      im.acceptor.close(ec);
      im.retry.cancel();
    });
    im.core.pool.drain();  // every admitted job runs to its end; its answer is posted to its session
    if (im.timer) im.timer->stop();
    // Give the answers of finished jobs time to reach their clients (bounded: a client that never
    // reads is dropped by the write deadline).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(im.core.deps.config.read_timeout_ms);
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
