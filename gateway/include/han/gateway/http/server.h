// The gateway's HTTP/1.1 server (Boost.Beast): I/O threads read and write, a bounded pool of validator
// workers runs the episode work, so slow physics never blocks reads. `hanctl serve`, the tests and
// bench_gateway start it; SPEC §9 lists the endpoints (docs/openapi.yaml describes them).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "han/gateway/answer.h"
#include "han/gateway/config.h"
#include "han/registry/registry.h"
#include "han/validator/gate.h"

namespace han::gateway::http {

/// The episode work the server hands to its workers (bound to a Pipeline by `hanctl serve`): the HTTP
/// layer only moves bytes, checks keys and bounds queues; these make every decision about an episode.
struct EpisodeBackend {
  std::function<Answer(const nlohmann::json&)> submit_episode;    ///< POST /v1/episodes
  std::function<Answer(const nlohmann::json&)> validate_episode;  ///< POST /v1/validate
  std::function<Answer(std::string_view)> attestation;            ///< GET /v1/attestations/{hash}
  std::function<Answer()> latest_checkpoint;                      ///< GET /v1/log/checkpoint
  std::function<Answer()> make_checkpoint;                        ///< POST /v1/log/checkpoint, the timer
  /// Co-signer mode only (`hanctl serve --cosigner`); empty: the endpoints answer 503 not_ready.
  std::function<Answer(const nlohmann::json&)> cosign_attestation;  ///< POST /v1/cosign/attestation
  std::function<Answer(const nlohmann::json&)> cosign_checkpoint;   ///< POST /v1/cosign/checkpoint
  std::function<Answer(const nlohmann::json&)> cosign_entries;      ///< POST /v1/cosign/entries
};

struct ServerDeps {
  ServerConfig config;
  registry::Registry* registry = nullptr;      ///< ledgers, devices, log reads, API keys
  const validator::Gate* gate = nullptr;       ///< GET /v1/validator
  EpisodeBackend episodes;
  std::string oracle_address;                  ///< shown by /healthz
  std::function<std::uint64_t()> signatures_made;  ///< the oracle signer's count, for /metrics
  std::function<std::uint64_t()> clock;        ///< Unix seconds; empty = system clock
};

class Server {
 public:
  /// Binds `config.listen` (port 0 = any free port), starts the I/O threads, the workers and the
  /// checkpoint timer. Fails with `listen_failed` naming `server.listen`.
  static Result<std::unique_ptr<Server>> start(ServerDeps deps);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::string host() const;
  std::uint16_t port() const;

  /// SIGTERM: stop accepting, answer new requests 503, finish every job already admitted and write its
  /// answer, then stop. Idempotent; returns when everything has stopped.
  void shutdown();

  struct Impl;

 private:
  explicit Server(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace han::gateway::http
