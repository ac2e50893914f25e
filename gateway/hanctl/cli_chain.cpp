// hanctl chain publish|status: anchors the registry's newest LogCheckpoint on ProofRegistry (issue 8) and
// shows what the publisher has recorded. A thin shell over han::chain::Publisher: every transaction is
// recorded in the registry before it is sent, so running `publish` again after a crash resumes, never
// repeats. There is no claim command: no code path builds a claim transaction.
#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "han/chain/indexer.h"
#include "han/chain/publisher.h"
#include "key_files.h"

namespace hanctl {
namespace {

using nlohmann::json;
using han::registry::Registry;

struct ChainOptions {
  std::string db, rpc, keystore, password_file, vault, credits;
  std::vector<std::string> oracle_keystores, oracle_password_files;
  std::uint64_t confirmations = 2;
  unsigned timeout_s = 120, resend_after_s = 30;
};

// The registry as it was created: its recorded domain and pinned ledger config (a reopen with other values
// is refused, and publishing must not need the gateway's config file).
std::unique_ptr<Registry> open_registry(const std::string& path) {
  const han::registry::RegistryConfig config = take(Registry::open_read_only(path), 2)->config();
  return take(Registry::open(path, config), 2);
}

json publication_json(const han::registry::Publication& p) {
  json attempts = json::array();
  for (const auto& a : p.attempts)
    attempts.push_back({{"tx_hash", a.tx_hash.hex()}, {"max_fee_per_gas", han::to_decimal(a.max_fee)},
                        {"max_priority_fee_per_gas", han::to_decimal(a.priority_fee)}, {"created_at", a.created_at}});
  return {{"tree_size", p.tree_size},
          {"digest", p.digest.hex()},
          {"sender", p.sender.checksummed()},
          {"nonce", p.nonce},
          {"status", std::string(han::registry::publication_status_name(p.status))},
          {"tx_hash", p.tx_hash ? json(p.tx_hash->hex()) : json(nullptr)},
          {"block_number", p.block_number ? json(*p.block_number) : json(nullptr)},
          {"attempts", attempts}};
}

// The checkpoint to anchor: the current tree signed here with the given oracle keys, or, without them, the
// newest one the gateway already signed (co-signed by its quorum).
han::registry::StoredCheckpoint checkpoint_to_publish(Registry& reg, const std::vector<han::PrivateKey>& oracles) {
  if (oracles.empty()) {
    auto latest = take(reg.latest_checkpoint(), 1);
    if (!latest) throw ExitError{1, "the registry has no signed checkpoint yet (or give --oracle-keystore)"};
    return *latest;
  }
  return take(reg.make_checkpoint(unix_now_s(), [&](const han::Bytes32& digest) {
    std::vector<han::Signature> sigs;
    for (const auto& k : oracles) sigs.push_back(han::sign_digest(k, digest));
    return han::Result<std::vector<han::Signature>>(sigs);
  }), 1);
}

void publish(const ChainOptions& o) {
  if (o.oracle_keystores.size() != o.oracle_password_files.size())
    throw ExitError{2, "give one --oracle-password-file per --oracle-keystore"};
  auto reg = open_registry(o.db);
  auto rpc = take(han::chain::RpcClient::connect(o.rpc), 2);
  const auto sender = load_keystore(o.keystore, read_password_file(o.password_file));
  std::vector<han::PrivateKey> oracles;
  for (std::size_t i = 0; i < o.oracle_keystores.size(); ++i)
    oracles.push_back(load_keystore(o.oracle_keystores[i], read_password_file(o.oracle_password_files[i])));

  han::chain::PublisherConfig pc;
  pc.confirmations = o.confirmations;
  pc.resend_after = std::chrono::seconds(o.resend_after_s);
  auto publisher = take(han::chain::Publisher::create(*reg, rpc, sender, pc), 1);
  take(publisher.resume(unix_now_s()), 1);  // after a crash

  const auto checkpoint = checkpoint_to_publish(*reg, oracles);
  const std::uint64_t size = checkpoint.checkpoint.tree_size;
  std::cerr << "chain publish: checkpoint " << size << " root " << checkpoint.checkpoint.root_hash.hex() << "\n";
  take(publisher.publish(checkpoint, unix_now_s()), 1);
  take(publisher.wait_final(size, std::chrono::seconds(o.timeout_s)), 1);
  const auto p = take(reg->publication(size), 1).value();
  std::cout << publication_json(p).dump(2) << "\n";
  if (p.status != han::registry::PublicationStatus::confirmed)
    throw ExitError{1, "checkpoint " + std::to_string(size) + " reverted on chain (transaction " + p.tx_hash->hex() + ")"};
}

// Mirrors VeHanVault and MotionCreditManager events into the ledgers (idempotent by event id).
void index(const ChainOptions& o) {
  if (o.vault.empty() && o.credits.empty()) throw ExitError{2, "give --vault and/or --credits"};
  auto reg = open_registry(o.db);
  auto rpc = take(han::chain::RpcClient::connect(o.rpc), 2);
  han::chain::IndexerConfig ic;
  ic.confirmations = o.confirmations;
  if (!o.vault.empty()) ic.ve_vault = take(han::Address::parse(o.vault), 2);
  if (!o.credits.empty()) ic.credit_manager = take(han::Address::parse(o.credits), 2);
  const auto r = take(han::chain::index_chain_events(rpc, *reg, ic), 1);
  std::cout << json{{"from_block", r.from_block}, {"to_block", r.to_block}, {"ve_events", r.ve_events},
                    {"purchases", r.purchases}}.dump(2)
            << "\n";
}

void status(const ChainOptions& o) {
  auto reg = take(Registry::open_read_only(o.db), 2);
  json out = json::array();
  for (const auto& cp : take(reg->checkpoints(), 1)) {
    if (auto p = take(reg->publication(cp.checkpoint.tree_size), 1)) out.push_back(publication_json(*p));
  }
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void register_chain_commands(CLI::App& app) {
  auto opts = std::make_shared<ChainOptions>();
  auto* chain = app.add_subcommand("chain", "On-chain anchoring of log checkpoints (ProofRegistry)");
  chain->require_subcommand(1);

  auto* pub = chain->add_subcommand(
      "publish", "Anchor the newest signed checkpoint (or sign the current tree's with --oracle-keystore); resumes "
                 "after a crash");
  pub->add_option("--db", opts->db, "Registry database file")->required();
  pub->add_option("--rpc", opts->rpc, "JSON-RPC URL of the chain node (http://HOST:PORT)")->required();
  pub->add_option("--keystore", opts->keystore, "Keystore of the account that pays for the transaction")->required();
  pub->add_option("--password-file", opts->password_file, "Its password file")->required();
  pub->add_option("--oracle-keystore", opts->oracle_keystores,
                  "Oracle keystore (repeat for m of n); none: the gateway's newest (co-)signed checkpoint");
  pub->add_option("--oracle-password-file", opts->oracle_password_files, "Password file of each oracle keystore");
  pub->add_option("--confirmations", opts->confirmations, "Blocks deep before confirmed (1 = mined)")
      ->capture_default_str();
  pub->add_option("--timeout", opts->timeout_s, "Seconds to wait for confirmation")->capture_default_str();
  pub->add_option("--resend-after", opts->resend_after_s, "Seconds without a receipt before a fee-bumped replacement")
      ->capture_default_str();
  pub->callback([opts] { publish(*opts); });

  auto* ix = chain->add_subcommand("index", "Mirror veHAN lock and credit purchase events into the ledgers");
  ix->add_option("--db", opts->db, "Registry database file")->required();
  ix->add_option("--rpc", opts->rpc, "JSON-RPC URL of the chain node (http://HOST:PORT)")->required();
  ix->add_option("--vault", opts->vault, "VeHanVault address");
  ix->add_option("--credits", opts->credits, "MotionCreditManager address");
  ix->add_option("--confirmations", opts->confirmations, "Blocks deep before an event is read (1 = the head)")
      ->capture_default_str();
  ix->callback([opts] { index(*opts); });

  auto* st = chain->add_subcommand("status", "Print the recorded publications (pending / mined / confirmed)");
  st->add_option("--db", opts->db, "Registry database file")->required();
  st->callback([opts] { status(*opts); });
}

}  // namespace hanctl
