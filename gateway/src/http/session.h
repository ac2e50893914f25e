// One TCP connection: HTTP/1.1 keep-alive, header and body limits (431/413), a read deadline for slow
// clients, and no read while an answer is pending (answers go out in request order). The header is read
// and the request routed, authorized and rate-limited (404/405/401/403/429) before the body is read.
#pragma once

#include <atomic>
#include <memory>

#include <boost/asio/ip/tcp.hpp>

#include "dispatch.h"
#include "han/gateway/config.h"

namespace han::gateway::http {

struct SessionContext {
  Dispatcher& dispatcher;
  Metrics& metrics;
  const ServerConfig& config;
  const std::atomic<bool>& draining;
  std::atomic<long>& pending;  ///< requests dispatched whose answer is not yet written
  std::atomic<long>& connections;  ///< sessions alive (the acceptor refuses beyond config.max_connections)
};

/// Starts serving `socket` (which must be bound to a strand); the session keeps itself alive.
void start_session(boost::asio::ip::tcp::socket socket, SessionContext& ctx);

}  // namespace han::gateway::http
