#include "han/gateway/http/serve.h"
#include "han/gateway/signer.h"

namespace han::gateway::http {

EpisodeBackend episode_backend(const Pipeline& p) {
  EpisodeBackend b;
  b.validate_episode = [&p](const nlohmann::json& j) { return p.validate_episode(j); };
  b.attestation = [&p](std::string_view h) { return p.attestation(h); };
  b.latest_checkpoint = [&p] { return p.latest_checkpoint(); };
  if (p.is_cosigner()) {
    b.cosign_attestation = [&p](const nlohmann::json& j) { return p.cosign_attestation(j); };
    b.cosign_checkpoint = [&p](const nlohmann::json& j) { return p.cosign_checkpoint(j); };
    b.cosign_entries = [&p](const nlohmann::json& j) { return p.cosign_entries(j); };
    return b;
  }
  b.submit_episode = [&p](const nlohmann::json& j) { return p.submit_episode(j); };
  b.make_checkpoint = [&p] { return p.make_checkpoint(); };
  return b;
}

ServerDeps server_deps(const ServerConfig& config, const GatewayHandle& handle) {
  ServerDeps deps;
  deps.config = config;
  deps.registry = handle.registry.get();
  deps.gate = handle.gate.get();
  deps.episodes = episode_backend(*handle.pipeline);
  deps.oracle_address = handle.oracle_address;
  deps.signatures_made = [signer = handle.signer] { return signer->signatures_made(); };
  return deps;
}

}  // namespace han::gateway::http
