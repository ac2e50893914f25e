// One parsed HTTP request as the router and the handlers see it (no Beast types past the session).
#pragma once

#include <map>
#include <optional>
#include <string>

#include "han/registry/records.h"

namespace han::gateway::http {

struct Request {
  std::string method;                            ///< "GET", "POST", …
  std::string path;                              ///< without the query
  std::map<std::string, std::string> query;      ///< decoded ?a=b&c=d
  std::map<std::string, std::string> params;     ///< {name} segments of the matched route
  std::string authorization;                     ///< the raw header; never logged
  std::string body;
  std::string remote;                            ///< peer address, for logs

  // Filled by the dispatcher after authentication.
  std::optional<registry::Role> role;
  std::string client_id;                         ///< a hash of the API key (rate limits, queues); never the key
};

/// Splits "path?query" and percent-decodes the query (a malformed escape leaves the pair as is).
void split_target(std::string_view target, Request& out);

}  // namespace han::gateway::http
