#include "han/chain/http_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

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

}  // namespace

// Beast's stream timeouts apply to asynchronous operations only (a blocking connect, write or read waits
// as long as the peer likes): the exchange runs as one chain of them, so `timeout` bounds it all.
Result<HttpResponse> http_request(const HttpUrl& server, const HttpRequest& r) {
  try {
    boost::asio::io_context io;
    tcp::resolver resolver(io);
    beast::tcp_stream stream(io);
    const auto endpoints = resolver.resolve(server.host, server.port);
    auto req = request_of(server, r);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(r.body_limit);
    beast::error_code failed;
    stream.expires_after(r.timeout);
    stream.async_connect(endpoints, [&](beast::error_code ec, const tcp::endpoint&) {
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

}  // namespace han::chain
