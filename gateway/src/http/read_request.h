// From HTTP bytes to a Request, in one place for the socket session and the socket-less exchange (the
// fuzz target): the header and body limits, and the refusal for a request that cannot be read whole
// (413 body, 431 headers, 400 malformed).
#pragma once

#include <string>
#include <string_view>
#include <variant>

#include <boost/beast/http.hpp>

#include "han/gateway/answer.h"
#include "han/gateway/config.h"
#include "request.h"

namespace han::gateway::http {

using RequestParser = boost::beast::http::request_parser<boost::beast::http::string_body>;

/// The config's header and body limits on a fresh parser.
void apply_limits(RequestParser& parser, const ServerConfig& config);
/// The answer to a request that could not be read (any error but the end of the stream or a timeout).
Answer read_refusal(const boost::beast::error_code& ec, const ServerConfig& config);
/// The request line and headers as the router sees them (the query split, the Authorization header kept,
/// never logged), without the body: what the session routes and authorizes before it reads one.
Request request_head(const boost::beast::http::request<boost::beast::http::string_body>& msg, std::string remote);
/// The parsed message as the router sees it: request_head() plus the body.
Request to_request(boost::beast::http::request<boost::beast::http::string_body>&& msg, std::string remote);

/// One request from the front of `raw` without a socket, as the session would read it.
struct ReadBytes {
  std::variant<std::monostate, Request, Answer> got;  ///< monostate: `raw` ends before the request does
  std::size_t used = 0;                               ///< bytes of `raw` the request took
  bool keep_alive = false;
};
ReadBytes read_request_bytes(std::string_view raw, const ServerConfig& config);

}  // namespace han::gateway::http
