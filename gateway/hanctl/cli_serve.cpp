// hanctl serve: the HTTP gateway on a data dir (SPEC §9, §10). First run in an empty DIR creates the
// database and, in development mode, a development oracle keystore. Prints `listening on http://HOST:PORT`
// when ready; SIGTERM or SIGINT drains (admitted work finishes, its answers are written) and exits 0.
#include <csignal>
#include <iostream>

#include <spdlog/spdlog.h>

#include "commands.h"
#include "han/gateway/http/server.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"

namespace hanctl {

namespace {

namespace gw = han::gateway;

struct ServeOptions {
  std::string data_dir, config, listen;
  bool cosigner = false;
};

// The HTTP layer's view of the pipeline: every episode decision stays in the Pipeline.
gw::http::EpisodeBackend backend_of(const gw::Pipeline& p) {
  gw::http::EpisodeBackend b;
  b.validate_episode = [&p](const nlohmann::json& j) { return p.validate_episode(j); };
  b.attestation = [&p](std::string_view h) { return p.attestation(h); };
  b.latest_checkpoint = [&p] { return p.latest_checkpoint(); };
  if (p.is_cosigner()) {  // takes work only from its leader, signs no checkpoint of its own
    b.cosign_attestation = [&p](const nlohmann::json& j) { return p.cosign_attestation(j); };
    b.cosign_checkpoint = [&p](const nlohmann::json& j) { return p.cosign_checkpoint(j); };
    return b;
  }
  b.submit_episode = [&p](const nlohmann::json& j) { return p.submit_episode(j); };
  b.make_checkpoint = [&p] { return p.make_checkpoint(); };
  return b;
}

// Blocks SIGTERM/SIGINT in this thread and every thread started after it; serve() waits for them.
sigset_t block_stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

void serve(const ServeOptions& o) {
  const sigset_t stop = block_stop_signals();
  auto config = gw::load_gateway_config(o.config);
  if (!config) throw ExitError{2, describe(config.error())};
  if (!o.listen.empty()) config->server.listen = o.listen;
  spdlog::set_pattern("%v");  // every line is one JSON object (http/json_log.h)
  auto handle = gw::open_gateway(o.data_dir, *config, o.cosigner);
  if (!handle) throw ExitError{2, describe(handle.error())};
  for (const auto& note : handle->notes) std::cerr << "serve: " << note << "\n";

  gw::http::ServerDeps deps;
  deps.config = config->server;
  deps.registry = handle->registry.get();
  deps.gate = handle->gate.get();
  deps.episodes = backend_of(*handle->pipeline);
  deps.oracle_address = handle->oracle_address;
  deps.signatures_made = [signer = handle->signer] { return signer->signatures_made(); };
  auto server = gw::http::Server::start(std::move(deps));
  if (!server) throw ExitError{2, describe(server.error())};
  std::cout << (o.cosigner ? "co-signer " : "") << "oracle " << handle->oracle_address << "\n"
            << "listening on http://" << (*server)->host() << ":" << (*server)->port() << std::endl;

  int sig = 0;
  sigwait(&stop, &sig);
  std::cerr << "serve: " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << ", draining\n";
  (*server)->shutdown();
  std::cerr << "serve: stopped\n";
}

}  // namespace

void register_serve_commands(CLI::App& app) {
  auto opts = std::make_shared<ServeOptions>();
  auto* s = app.add_subcommand("serve", "Run the HTTP gateway (SPEC §9) on a data folder");
  s->add_option("--data-dir", opts->data_dir, "Data folder (created on first run)")->required();
  s->add_option("--config", opts->config, "Gateway config (TOML; default config/gateway.toml)");
  s->add_option("--listen", opts->listen, "HOST:PORT (default from config: 127.0.0.1:8740; port 0 = any free)");
  s->add_flag("--cosigner", opts->cosigner,
              "Run as a quorum co-signer: own key, gate and signing record; signs only the leader's proposals it "
              "re-derives (POST /v1/cosign/*), takes no episodes itself");
  s->callback([opts] { serve(*opts); });
}

}  // namespace hanctl
