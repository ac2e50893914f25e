// libFuzzer target: the HTTP request path up to the handler, without a socket (gateway/src/http/core.h's
// exchange(): Beast's parser with the server's limits, routing, API keys and roles, rate limits, the
// validator pool, every route's body and query reading, with a real SQLite registry). The episode work is
// an echo here (fuzz_episode drives the episode request reader). Up to four pipelined requests per input.
// Invariants beyond no crash / no sanitizer report: every answer is a status 200–599 with a JSON body; every
// 4xx/5xx is {error, detail, field} with strings; no handler throws (no 500); no answer quotes an API key
// that the request body did not contain.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "core.h"

namespace {

namespace http = han::gateway::http;
using han::gateway::Answer;
using han::registry::Role;

constexpr std::uint64_t kNow = 1'800'000'000;
// The seeds' keys (tests/fuzz/corpus/http/): the fuzzer finds the rest of the paths behind them.
constexpr std::pair<Role, const char*> kKeys[] = {{Role::ingest, "fuzz-ingest-key-0123456789"},
                                                  {Role::indexer, "fuzz-indexer-key-0123456789"},
                                                  {Role::auditor, "fuzz-auditor-key-0123456789"},
                                                  {Role::admin, "fuzz-admin-key-0123456789"}};

http::ServerDeps deps_for(han::registry::Registry* reg) {
  http::ServerDeps d;
  d.registry = reg;
  d.config.validator_workers = 1;
  d.config.queue_capacity = 8;
  d.config.queue_per_key = 8;
  d.config.max_body_bytes = 1u << 16;
  d.config.max_header_bytes = 4096;
  d.config.rate_per_s = 1e9;  // the limiter is exercised, but never refuses every later input
  d.config.rate_burst = 1u << 30;
  d.oracle_address = "0x0000000000000000000000000000000000000001";
  d.clock = [] { return kNow; };
  d.signatures_made = [] { return std::uint64_t{0}; };
  auto echo = [](int status) {
    return [status](const nlohmann::json& body) { return Answer{status, {{"echo", body}}, {}}; };
  };
  d.episodes.submit_episode = echo(201);
  d.episodes.validate_episode = echo(200);
  d.episodes.attestation = [](std::string_view) { return han::gateway::error_answer(404, "not_found", "no such attestation", "hash"); };
  d.episodes.latest_checkpoint = [] { return han::gateway::error_answer(404, "no_checkpoint", "none yet"); };
  d.episodes.make_checkpoint = [] { return Answer{201, {{"treeSize", 0}}, {}}; };
  return d;
}

struct Harness {
  std::filesystem::path dir;
  std::unique_ptr<han::registry::Registry> registry;
  std::unique_ptr<http::Core> core;

  Harness() {
    dir = std::filesystem::temp_directory_path() / ("han_fuzz_http_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    han::registry::RegistryConfig rc;
    rc.ledger.tge_time = kNow - 86400;
    auto reg = han::registry::Registry::open((dir / "r.db").string(), rc);
    if (!reg) __builtin_trap();
    registry = std::move(*reg);
    for (const auto& [role, secret] : kKeys) {
      if (!registry->add_api_key(std::string(han::registry::role_name(role)), role, secret, kNow).ok()) __builtin_trap();
    }
    core = std::make_unique<http::Core>(deps_for(registry.get()));
  }
  ~Harness() {
    core.reset();  // joins the worker before the registry goes
    registry.reset();
    std::filesystem::remove_all(dir);
  }
};

// The request's bytes with every Authorization header line's value cut out (case-insensitive name, as
// Beast matches it).
std::string without_authorization(std::string_view request) {
  std::string out;
  for (std::size_t start = 0; start < request.size();) {
    auto end = request.find('\n', start);
    end = end == std::string_view::npos ? request.size() : end + 1;
    std::string_view line = request.substr(start, end - start);
    constexpr std::string_view kName = "authorization:";
    const bool is_auth = line.size() >= kName.size() &&
                         std::equal(kName.begin(), kName.end(), line.begin(),
                                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
    out.append(is_auth ? std::string_view("\n") : line);
    start = end;
  }
  return out;
}

void check(const Answer& a, std::string_view request_bytes) {
  if (a.status < 200 || a.status > 599 || a.status == 500) __builtin_trap();
  const std::string body = a.body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (a.status >= 400) {
    const auto& b = a.body;
    if (!b.is_object() || !b.contains("error") || !b["error"].is_string() || !b.contains("detail") ||
        !b["detail"].is_string() || !b.contains("field") || !b["field"].is_string()) {
      __builtin_trap();
    }
  }
  const std::string echoable = without_authorization(request_bytes);
  for (const auto& [role, secret] : kKeys) {
    (void)role;
    const std::string_view s(secret);
    // Only an echo of what the request itself says outside its Authorization header (its path, its body)
    // may hold a key; the header's value never comes back.
    if (body.find(s) != std::string::npos && echoable.find(s) == std::string::npos) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Harness harness;
  std::string_view raw(reinterpret_cast<const char*>(data), size);
  for (int i = 0; i < 4 && !raw.empty(); ++i) {
    const auto ex = http::exchange(*harness.core, raw);
    if (ex.answer) check(*ex.answer, raw.substr(0, ex.used));
    if (!ex.answer || !ex.keep_alive || ex.used == 0) break;
    raw.remove_prefix(ex.used);
  }
  return 0;
}
