// hanctl apikey create|revoke: API keys for the HTTP gateway (SPEC §9 roles). The registry keeps only
// a SHA-256 of each key; the secret is printed once, on stdout, and nowhere else.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.h"
#include "han/eip712/random.h"
#include "han/eip712/secp256k1.h"
#include "han/gateway/pipeline.h"

namespace hanctl {

namespace {

// The keys live in the registry: with `serve --db URI`, the instances' shared database.
constexpr const char* kDbHelp = "Registry database: the postgresql:// URI the instances serve (default: the SQLite file in DIR)";

struct ApiKeyOptions {
  std::string data_dir, config, role, id, db;
};

std::optional<han::registry::Role> parse_role(const std::string& s) {
  for (auto r : {han::registry::Role::ingest, han::registry::Role::indexer, han::registry::Role::auditor,
                 han::registry::Role::admin}) {
    if (han::registry::role_name(r) == s) return r;
  }
  return std::nullopt;
}

// The random part as hex: 256 bits from the OS CSPRNG.
std::string random_hex(std::size_t bytes) {
  std::vector<std::uint8_t> raw(bytes);
  han::random_bytes(raw);
  std::string hex = han::to_hex(raw).substr(2);
  han::secure_wipe(raw.data(), raw.size());
  return hex;
}

// A key made in a mistyped folder would make a new, empty gateway there (a development keystore and a
// registry) and the running one would refuse it: the folder must exist (a first run makes it first).
han::gateway::GatewayHandle open(const ApiKeyOptions& o) {
  if (std::error_code ec; !std::filesystem::is_directory(o.data_dir, ec))
    throw ExitError{2, "--data-dir " + o.data_dir + " is not a folder: give the gateway's data folder (for a new "
                       "gateway, create the folder first)"};
  const auto config = take(han::gateway::load_gateway_config(o.config), 2);
  auto gw = take(han::gateway::open_gateway(o.data_dir, config, false, o.db), 2);
  for (const auto& note : gw.notes) std::cerr << "apikey: " << note << "\n";
  return gw;
}

void create(const ApiKeyOptions& o) {
  const auto role = parse_role(o.role);
  if (!role) throw ExitError{2, "--role must be ingest, indexer, auditor or admin"};
  auto gw = open(o);
  const std::string id = o.id.empty() ? "key-" + random_hex(6) : o.id;
  std::string secret = "han_" + random_hex(32);
  const auto added = gw.registry->add_api_key(id, *role, secret, unix_now_s());
  if (!added) {
    han::secure_wipe(secret.data(), secret.size());
    throw ExitError{2, describe(added.error())};
  }
  std::cerr << "apikey: created " << id << " (role " << o.role << "); the key is shown once, below\n";
  std::cout << secret << std::endl;
  han::secure_wipe(secret.data(), secret.size());
}

void revoke(const ApiKeyOptions& o) {
  auto gw = open(o);
  take(gw.registry->revoke_api_key(o.id), 1);
  std::cerr << "apikey: revoked " << o.id << "\n";
}

}  // namespace

void register_apikey_commands(CLI::App& app) {
  auto opts = std::make_shared<ApiKeyOptions>();
  auto* group = app.add_subcommand("apikey", "API keys of the HTTP gateway (roles ingest, indexer, auditor, admin)");
  group->require_subcommand(1);
  auto* c = group->add_subcommand("create", "Create a key; prints the secret once on stdout");
  c->add_option("--data-dir", opts->data_dir, "The gateway's data folder")->required();
  c->add_option("--role", opts->role, "ingest | indexer | auditor | admin")->required();
  c->add_option("--id", opts->id, "A name for the key (default: random)");
  c->add_option("--config", opts->config, "Gateway config (TOML; default config/gateway.toml)");
  c->add_option("--db", opts->db, kDbHelp);
  c->callback([opts] { create(*opts); });
  auto* r = group->add_subcommand("revoke", "Revoke a key by its id");
  r->add_option("--data-dir", opts->data_dir, "The gateway's data folder")->required();
  r->add_option("--id", opts->id, "The key's id")->required();
  r->add_option("--config", opts->config, "Gateway config (TOML; default config/gateway.toml)");
  r->add_option("--db", opts->db, kDbHelp);
  r->callback([opts] { revoke(*opts); });
}

}  // namespace hanctl
