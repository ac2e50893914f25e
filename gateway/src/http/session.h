// One TCP connection: HTTP/1.1 keep-alive, header and body limits (431/413), a read deadline for slow
// clients, and no read while an answer is pending (answers go out in request order). The header is read
// and the request routed, authorized and rate-limited (404/405/401/403/429) before the body is read.
#pragma once

#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include <boost/asio/ip/tcp.hpp>

#include "dispatch.h"
#include "han/gateway/config.h"

namespace han::gateway::http {

/// Open connections per client address: the acceptor admits (below the per-address cap), the session's
/// end releases. Any thread.
class AddressCounts {
 public:
  bool try_add(const boost::asio::ip::address& a, unsigned limit) {
    std::lock_guard l(mu_);
    unsigned& n = counts_[client_of(a)];
    if (n >= limit) return false;
    ++n;
    return true;
  }
  void remove(const boost::asio::ip::address& a) {
    std::lock_guard l(mu_);
    const auto it = counts_.find(client_of(a));
    if (it != counts_.end() && --it->second == 0) counts_.erase(it);
  }

  /// The client an address counts for: an IPv4 address as itself (also when it arrives IPv4-mapped on a
  /// dual-stack socket), an IPv6 address by its /64 — one host or home line holds a whole /64, so a cap
  /// per single IPv6 address would cap nobody.
  static boost::asio::ip::address client_of(const boost::asio::ip::address& a) {
    if (!a.is_v6()) return a;
    const auto v6 = a.to_v6();
    if (v6.is_v4_mapped()) return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, v6);
    auto bytes = v6.to_bytes();
    std::fill(bytes.begin() + 8, bytes.end(), 0);
    return boost::asio::ip::address_v6(bytes);
  }

 private:
  std::mutex mu_;
  std::map<boost::asio::ip::address, unsigned> counts_;  ///< only addresses with a connection open
};

struct SessionContext {
  Dispatcher& dispatcher;
  Metrics& metrics;
  const ServerConfig& config;
  const std::atomic<bool>& draining;
  std::atomic<long>& pending;  ///< requests dispatched whose answer is not yet written
  std::atomic<long>& connections;  ///< sessions alive (the acceptor refuses beyond config.max_connections)
  AddressCounts& addresses;        ///< sessions alive per client address (config.max_connections_per_ip)
};

/// Starts serving `socket` (which must be bound to a strand); the session keeps itself alive. `counted`:
/// the address the acceptor counted in ctx.addresses for it, released when the session ends.
void start_session(boost::asio::ip::tcp::socket socket, SessionContext& ctx,
                   std::optional<boost::asio::ip::address> counted);

}  // namespace han::gateway::http
