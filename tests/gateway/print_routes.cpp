// The route table the HTTP server serves, as JSON on stdout: [{method, path, roles, pooled, rateLimited}]
// for tests/node/openapi_routes.mjs, which holds docs/openapi.yaml to it. Read from the server's own Core
// (every add_*_routes), so a route added anywhere is listed without being named a second time.
//   http_route_table > routes.json
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core.h"  // gateway/src/http

namespace {

using nlohmann::json;
using namespace han;

json route_table(registry::Registry& reg) {
  gateway::http::ServerDeps deps;
  deps.config.validator_workers = 1;
  deps.registry = &reg;
  gateway::http::Core core(std::move(deps));
  json out = json::array();
  for (const auto& r : core.router.routes()) {
    json roles = json::array();
    for (auto role : r.roles) roles.push_back(std::string(registry::role_name(role)));
    out.push_back({{"method", r.method}, {"path", r.pattern}, {"roles", roles}, {"pooled", r.pooled},
                   {"rateLimited", r.rate_limited}});
  }
  return out;
}

}  // namespace

int main() {
  namespace fs = std::filesystem;
  // The routes need a registry to bind to; an empty one in a folder of its own, removed on the way out.
  char tmpl[] = "/tmp/han_route_table_XXXXXX";
  if (!::mkdtemp(tmpl)) {
    std::perror("mkdtemp");
    return 1;
  }
  const fs::path dir = tmpl;
  int rc = 0;
  {
    auto reg = registry::Registry::open((dir / "registry.db").string(), registry::RegistryConfig{});
    if (reg) {
      std::cout << route_table(**reg).dump(2) << "\n";
    } else {
      std::cerr << "http_route_table: " << reg.error().detail << "\n";
      rc = 1;
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return rc;
}
