// A small blocking HTTP/1.1 client (Boost.Beast): one short-lived connection per request, bounded by a
// deadline (the name lookup, connect, send and receive together). The JSON-RPC client, the quorum leader
// (calls to its co-signers) and `hanctl audit --gateway` use it. Library code: unreachable servers are
// Errors, never exceptions.
//
// Error codes: invalid_url (field "url"), http_unreachable (lookup/connect/send/receive failed or timed out).
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "han/eip712/result.h"

namespace han::chain {

/// http://HOST:PORT[/PATH], split. Plain HTTP only (loopback, or a TLS-terminating proxy).
struct HttpUrl {
  std::string host, port, target;  ///< target: the path ("/" when none)
  std::string origin() const { return "http://" + host + ":" + port; }
};
Result<HttpUrl> parse_http_url(std::string_view url);

struct HttpResponse {
  int status = 0;
  std::string body;
};

struct HttpRequest {
  std::string method = "GET";
  std::string target = "/";     ///< path and query
  std::string body;             ///< sent as application/json when not empty
  std::string bearer;           ///< `Authorization: Bearer …` when not empty (never logged)
  std::chrono::milliseconds timeout{10000};  ///< for the whole request, the name lookup included
  std::size_t body_limit = 64u << 20;
};

/// One request to `server` (its host and port; its path is ignored, `request.target` is used).
Result<HttpResponse> http_request(const HttpUrl& server, const HttpRequest& request);

}  // namespace han::chain
