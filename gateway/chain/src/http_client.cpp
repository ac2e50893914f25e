#include "han/chain/http_client.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "http_resolve.h"

namespace han::chain {

namespace beast = boost::beast;
namespace http = beast::http;
using tcp = boost::asio::ip::tcp;

Result<HttpUrl> parse_http_url(std::string_view url) {
  constexpr std::string_view kScheme = "http://";
  if (!url.starts_with(kScheme)) return make_error("invalid_url", "the URL must start with http://", "url");
  const std::string rest(url.substr(kScheme.size()));
  const auto slash = rest.find('/');
  const std::string authority = rest.substr(0, slash);
  const auto colon = authority.rfind(':');
  HttpUrl u;
  u.host = authority.substr(0, colon);
  u.port = colon == std::string::npos ? "80" : authority.substr(colon + 1);
  u.target = slash == std::string::npos ? "/" : rest.substr(slash);
  if (u.host.empty() || u.port.empty() || u.port.find_first_not_of("0123456789") != std::string::npos ||
      u.port.size() > 5)
    return make_error("invalid_url", "expected http://HOST:PORT[/PATH]", "url");
  return u;
}

namespace {

http::request<http::string_body> request_of(const HttpUrl& server, const HttpRequest& r) {
  http::request<http::string_body> req{http::string_to_verb(r.method), r.target, 11};
  req.set(http::field::host, server.host + ":" + server.port);
  req.set(http::field::user_agent, "han-gateway");
  if (!r.body.empty()) req.set(http::field::content_type, "application/json");
  if (!r.bearer.empty()) req.set(http::field::authorization, "Bearer " + r.bearer);
  req.body() = r.body;
  req.prepare_payload();
  return req;
}

using Deadline = std::chrono::steady_clock::time_point;

// Where a lookup's answer meets its caller: shared, as a lookup past the deadline outlives the call.
struct Lookup {
  std::mutex mu;
  std::condition_variable done;
  std::optional<Result<detail::Endpoints>> answer;
};

// getaddrinfo through Asio's blocking resolver, with `flags`.
Result<detail::Endpoints> addresses_of(const std::string& host, const std::string& port,
                                       tcp::resolver::flags flags) {
  boost::asio::io_context io;
  tcp::resolver resolver(io);
  beast::error_code ec;
  const auto found = resolver.resolve(host, port, flags, ec);
  if (ec) return make_error("http_unreachable", "http://" + host + ":" + port + ": " + ec.message(), "url");
  return detail::Endpoints(found.begin(), found.end());
}

// A numeric host needs no lookup: getaddrinfo with AI_NUMERICHOST answers at once, or refuses a name.
std::optional<detail::Endpoints> numeric_endpoints(const HttpUrl& server) {
  auto found = addresses_of(server.host, server.port, tcp::resolver::numeric_host | tcp::resolver::numeric_service);
  if (!found) return std::nullopt;
  return std::move(*found);
}

// Lookups past their deadline still hold a thread each; while DNS is down, new ones are refused beyond this.
constexpr int kMaxLookups = 64;
std::atomic<int> lookups_in_flight{0};

// getaddrinfo cannot be interrupted: Asio's async_resolve runs it on a private thread, its cancel() reaches
// only a lookup not yet begun, and both io_context::run() and the resolver's destructor wait for one in
// progress. So the lookup runs on a detached thread of its own and the caller waits for it only until the
// deadline; one that outlives the deadline ends on its own (resolv.conf's timeout × attempts), unheard.
Result<detail::Endpoints> resolve_until(const HttpUrl& server, const detail::Resolve& resolve, Deadline deadline) {
  if (auto numeric = numeric_endpoints(server)) return std::move(*numeric);
  if (lookups_in_flight.fetch_add(1) >= kMaxLookups) {
    --lookups_in_flight;
    return make_error("http_unreachable", server.origin() + ": too many name lookups in progress", "url");
  }
  auto lookup = std::make_shared<Lookup>();
  try {
    std::thread([lookup, resolve, host = server.host, port = server.port] {
      auto answer = resolve(host, port);
      --lookups_in_flight;
      std::lock_guard lock(lookup->mu);
      lookup->answer = std::move(answer);
      lookup->done.notify_all();
    }).detach();
  } catch (const std::system_error& e) {
    --lookups_in_flight;
    return make_error("http_unreachable", server.origin() + ": no thread for the name lookup (" + e.what() + ")",
                      "url");
  }
  std::unique_lock lock(lookup->mu);
  if (!lookup->done.wait_until(lock, deadline, [&] { return lookup->answer.has_value(); }))
    return make_error("http_unreachable", server.origin() + ": name resolution timed out", "url");
  return std::move(*lookup->answer);
}

}  // namespace

namespace detail {

Result<Endpoints> resolve_by_name(const std::string& host, const std::string& port) {
  return addresses_of(host, port, tcp::resolver::flags());
}

// Beast's stream timeouts apply to asynchronous operations only (a blocking connect, write or read waits
// as long as the peer likes): the exchange runs as one chain of them, under what the lookup left of
// `timeout`, so `timeout` bounds it all.
Result<HttpResponse> http_request(const HttpUrl& server, const HttpRequest& r, const Resolve& resolve) {
  try {
    const Deadline deadline = std::chrono::steady_clock::now() + r.timeout;
    auto endpoints = resolve_until(server, resolve, deadline);
    if (!endpoints) return endpoints.error();
    boost::asio::io_context io;
    beast::tcp_stream stream(io);
    auto req = request_of(server, r);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(r.body_limit);
    beast::error_code failed;
    stream.expires_at(deadline);
    stream.async_connect(*endpoints, [&](beast::error_code ec, const tcp::endpoint&) {
      if (ec) return void(failed = ec);
      http::async_write(stream, req, [&](beast::error_code ec, std::size_t) {
        if (ec) return void(failed = ec);
        http::async_read(stream, buffer, parser, [&](beast::error_code ec, std::size_t) { failed = ec; });
      });
    });
    io.run();
    if (failed) throw boost::system::system_error(failed);
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    return HttpResponse{static_cast<int>(parser.get().result_int()), parser.get().body()};
  } catch (const boost::system::system_error& e) {
    return make_error("http_unreachable", server.origin() + ": " + e.code().message(), "url");
  }
}

}  // namespace detail

Result<HttpResponse> http_request(const HttpUrl& server, const HttpRequest& r) {
  return detail::http_request(server, r, detail::resolve_by_name);
}

}  // namespace han::chain
