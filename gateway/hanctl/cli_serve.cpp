// hanctl serve: the HTTP gateway on a data dir (SPEC §9, §10). First run in an empty DIR creates the
// database and, in development mode, a development oracle keystore. Prints `listening on http://HOST:PORT`
// when ready; SIGTERM or SIGINT drains (admitted work finishes, its answers are written) and exits 0.
// With [chain] enabled it also anchors the newest signed checkpoint on ProofRegistry (han::chain::AnchorLoop,
// in its own thread; docs/chain.md "Anchoring from serve").
#include <csignal>
#include <iostream>

#include <spdlog/spdlog.h>

#include "commands.h"
#include "han/chain/anchor_loop.h"
#include "han/gateway/http/json_log.h"
#include "han/gateway/http/serve.h"
#include "han/gateway/key_files.h"

namespace hanctl {

namespace {

namespace gw = han::gateway;

struct ServeOptions {
  std::string data_dir, config, listen, db;
  bool cosigner = false;
};

// Blocks SIGTERM/SIGINT in this thread and every thread started after it; serve() waits for them.
sigset_t block_stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

// The sender's key through the same owner-only file checks as the oracle keystore; errors name the field.
han::PrivateKey chain_sender(const gw::ChainConfig& c) {
  auto password = gw::read_password_file(c.password_file);
  if (!password) throw ExitError{2, "chain.password_file: " + password.error().detail};
  auto key = gw::load_keystore_file(c.keystore, *password);
  if (!key) throw ExitError{2, "chain.keystore: " + key.error().code + ": " + key.error().detail};
  return std::move(*key);
}

std::unique_ptr<han::chain::AnchorLoop> start_anchoring(const gw::ChainConfig& c, han::registry::Registry& registry) {
  if (!c.enabled) return nullptr;
  han::chain::AnchorLoopConfig ac;
  ac.rpc_url = c.rpc_url;
  ac.rpc_timeout = std::chrono::milliseconds(c.rpc_timeout_ms);
  ac.interval = std::chrono::seconds(c.anchor_interval_s);
  ac.publisher.confirmations = c.confirmations;
  ac.publisher.resend_after = std::chrono::seconds(c.resend_after_s);
  auto log = [](han::chain::AnchorLogLevel level, std::string_view msg, nlohmann::json fields) {
    using L = han::chain::AnchorLogLevel;
    const auto lv = level == L::error ? spdlog::level::err : level == L::warn ? spdlog::level::warn : spdlog::level::info;
    gw::http::log_json(lv, msg, std::move(fields));
  };
  return take(han::chain::AnchorLoop::start(registry, chain_sender(c), ac, log), 2);
}

void serve(const ServeOptions& o) {
  const sigset_t stop = block_stop_signals();
  auto config = take(gw::load_gateway_config(o.config), 2);
  if (!o.listen.empty()) config.server.listen = o.listen;
  spdlog::set_pattern("%v");  // every line is one JSON object (http/json_log.h)
  auto handle = take(gw::open_gateway(o.data_dir, config, o.cosigner, o.db), 2);
  for (const auto& note : handle.notes) std::cerr << "serve: " << note << "\n";

  // Before listening, so that a bad key file refuses to start; open_gateway refused [chain] for a co-signer.
  auto anchoring = start_anchoring(config.chain, *handle.registry);
  auto server = take(gw::http::Server::start(gw::http::server_deps(config.server, handle)), 2);
  std::cout << (o.cosigner ? "co-signer " : "") << "oracle " << handle.oracle_address << "\n"
            << "listening on http://" << server->host() << ":" << server->port() << std::endl;

  int sig = 0;
  sigwait(&stop, &sig);
  std::cerr << "serve: " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << ", draining\n";
  if (anchoring) anchoring->stop();  // the final checkpoint shutdown signs is anchored at the next start
  server->shutdown();
  std::cerr << "serve: stopped\n";
}

}  // namespace

void register_serve_commands(CLI::App& app) {
  auto opts = std::make_shared<ServeOptions>();
  auto* s = app.add_subcommand("serve", "Run the HTTP gateway (SPEC §9) on a data folder");
  s->add_option("--data-dir", opts->data_dir, "Data folder (created on first run)")->required();
  s->add_option("--config", opts->config, "Gateway config (TOML; default config/gateway.toml)");
  s->add_option("--db", opts->db,
                 "Registry database: a postgresql:// URI shared by several instances (default: the SQLite file in DIR)");
  s->add_option("--listen", opts->listen, "HOST:PORT (default from config: 127.0.0.1:8740; port 0 = any free)");
  s->add_flag("--cosigner", opts->cosigner,
              "Run as a quorum co-signer: own key, gate and signing record; signs only the leader's proposals it "
              "re-derives (POST /v1/cosign/*), takes no episodes itself");
  s->callback([opts] { serve(*opts); });
}

}  // namespace hanctl
