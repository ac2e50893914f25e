// The HTTP half of RpcClient: URL parsing and one POST per call over Boost.Beast, with a deadline.
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "han/chain/rpc_client.h"

namespace han::chain {

namespace beast = boost::beast;
namespace http = beast::http;
using tcp = boost::asio::ip::tcp;

Result<RpcClient> RpcClient::connect(const std::string& url, std::chrono::milliseconds timeout) {
  constexpr std::string_view kScheme = "http://";
  if (!url.starts_with(kScheme)) return make_error("invalid_rpc_url", "the RPC URL must start with http://", "rpc");
  const std::string rest = url.substr(kScheme.size());
  const auto slash = rest.find('/');
  const std::string authority = rest.substr(0, slash);
  const std::string target = slash == std::string::npos ? "/" : rest.substr(slash);
  const auto colon = authority.rfind(':');
  std::string host = authority.substr(0, colon);
  std::string port = colon == std::string::npos ? "80" : authority.substr(colon + 1);
  if (host.empty() || port.empty() || port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5)
    return make_error("invalid_rpc_url", "expected http://HOST:PORT[/PATH]", "rpc");
  return RpcClient(url, std::move(host), std::move(port), target, timeout);
}

RpcClient::RpcClient(std::string url, std::string host, std::string port, std::string target,
                     std::chrono::milliseconds timeout)
    : url_(std::move(url)), host_(std::move(host)), port_(std::move(port)), target_(std::move(target)),
      timeout_(timeout) {}

Result<std::string> RpcClient::post(const std::string& body) const {
  try {
    boost::asio::io_context io;
    tcp::resolver resolver(io);
    beast::tcp_stream stream(io);
    stream.expires_after(timeout_);
    stream.connect(resolver.resolve(host_, port_));
    http::request<http::string_body> req{http::verb::post, target_, 11};
    req.set(http::field::host, host_ + ":" + port_);
    req.set(http::field::content_type, "application/json");
    req.set(http::field::user_agent, "han-gateway");
    req.body() = body;
    req.prepare_payload();
    http::write(stream, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64u << 20);
    http::read(stream, buffer, parser);
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    const auto& res = parser.get();
    if (res.result() != http::status::ok)
      return make_error("rpc_http_status", "the RPC node answered HTTP " + std::to_string(res.result_int()), "rpc");
    return res.body();
  } catch (const boost::system::system_error& e) {
    return make_error("rpc_unreachable", "RPC " + host_ + ":" + port_ + ": " + e.code().message(), "rpc");
  }
}

}  // namespace han::chain
