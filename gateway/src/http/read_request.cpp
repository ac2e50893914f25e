#include "read_request.h"

namespace han::gateway::http {

namespace beast = boost::beast;
namespace bhttp = boost::beast::http;

void apply_limits(RequestParser& parser, const ServerConfig& config) {
  parser.body_limit(config.max_body_bytes);
  parser.header_limit(static_cast<std::uint32_t>(config.max_header_bytes));
}

Answer read_refusal(const beast::error_code& ec, const ServerConfig& config) {
  if (ec == bhttp::error::body_limit) {
    return error_answer(413, "body_too_large", "the body exceeds " + std::to_string(config.max_body_bytes) + " bytes", "body");
  }
  if (ec == bhttp::error::header_limit) {
    return error_answer(431, "headers_too_large", "the headers exceed " + std::to_string(config.max_header_bytes) + " bytes", "headers");
  }
  return error_answer(400, "bad_request", "malformed HTTP request: " + ec.message(), "request");
}

Request request_head(const bhttp::request<bhttp::string_body>& msg, std::string remote) {
  Request req;
  req.method = std::string(msg.method_string());
  split_target(std::string_view(msg.target().data(), msg.target().size()), req);
  req.authorization = std::string(msg[bhttp::field::authorization]);
  req.remote = std::move(remote);
  return req;
}

Request to_request(bhttp::request<bhttp::string_body>&& msg, std::string remote) {
  Request req = request_head(msg, std::move(remote));
  req.body = std::move(msg.body());
  return req;
}

// Feeds the bytes to the parser as a socket read would (all that arrived so far at once).
ReadBytes read_request_bytes(std::string_view raw, const ServerConfig& config) {
  RequestParser parser;
  apply_limits(parser, config);
  parser.eager(true);
  ReadBytes out;
  beast::error_code ec;
  while (!parser.is_done() && out.used < raw.size()) {
    const std::size_t n = parser.put(boost::asio::const_buffer(raw.data() + out.used, raw.size() - out.used), ec);
    out.used += n;
    if (ec == bhttp::error::need_more) return out;
    if (ec) {
      out.got = read_refusal(ec, config);
      return out;
    }
    if (n == 0) return out;
  }
  if (!parser.is_done()) return out;
  auto msg = parser.release();
  out.keep_alive = msg.keep_alive();
  out.got = to_request(std::move(msg), {});  // no peer: the caller names one if it has it
  return out;
}

}  // namespace han::gateway::http
