// Routes: method + path pattern (`{name}` segments capture) → handler, with the roles it needs and
// whether it runs on the validator pool. Unknown paths are 404, known paths with another method 405; HEAD
// is served by the path's GET route.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "han/gateway/answer.h"
#include "request.h"

namespace han::gateway::http {

using Handler = std::function<Answer(const Request&)>;

struct Route {
  std::string method;
  std::string pattern;                   ///< e.g. "/v1/attestations/{hash}"
  std::vector<registry::Role> roles;     ///< empty: public; admin passes every role check
  bool pooled = false;                   ///< runs on a validator worker (bounded queue), not the I/O thread
  bool text = false;                     ///< the answer body is a JSON string sent as text/plain (/metrics)
  Handler handle;
  bool rate_limited = true;              ///< each request takes a token of its key (false: the co-signer's leader)
};

class Router {
 public:
  void add(Route route);
  /// The matched route (params filled into `req`), or a 404/405 answer.
  std::variant<const Route*, Answer> match(Request& req) const;
  const std::vector<Route>& routes() const { return routes_; }

 private:
  std::vector<Route> routes_;
};

}  // namespace han::gateway::http
