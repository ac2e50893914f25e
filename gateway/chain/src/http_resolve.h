// Internal: how chain::http_request finds its server's addresses, replaceable so that a test can stand for
// a name lookup that hangs (no DNS server can be made to drop queries offline).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <boost/asio/ip/tcp.hpp>

#include "han/chain/http_client.h"

namespace han::chain::detail {

using Endpoints = std::vector<boost::asio::ip::tcp::endpoint>;
/// Blocking: the addresses of host:port, or why not.
using Resolve = std::function<Result<Endpoints>(const std::string& host, const std::string& port)>;

/// getaddrinfo, through Asio's blocking resolver.
Result<Endpoints> resolve_by_name(const std::string& host, const std::string& port);

/// http_request with `resolve` for the lookup; `request.timeout` bounds the lookup and the exchange together.
Result<HttpResponse> http_request(const HttpUrl& server, const HttpRequest& request, const Resolve& resolve);

}  // namespace han::chain::detail
