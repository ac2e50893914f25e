// hanctl audit: reconciles a registry database with the oracle set and the on-chain anchors (issue 8).
// Exit 0 only when everything reconciles; 1 with every discrepancy printed; 2 when it cannot run.
// --db FILE reads a registry database; --gateway URL reads a running gateway's public log endpoints.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "han/chain/audit.h"

namespace hanctl {
namespace {

using nlohmann::json;

struct AuditCli {
  std::string db, gateway, rpc, registry, oracles, state;
  std::size_t quorum = 0;
  bool json_out = false;
};

std::optional<han::chain::TrustedCheckpoint> read_state(const std::string& path) {
  if (path.empty() || !std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  const json j = json::parse(in, nullptr, false);
  auto root = han::Bytes32::from_hex(j.is_object() ? j.value("root_hash", "") : "");
  if (!j.is_object() || !j.contains("tree_size") || !j["tree_size"].is_number_unsigned() || !root)
    throw ExitError{2, "--state " + path + ": not an audit state file ({tree_size, root_hash})"};
  return han::chain::TrustedCheckpoint{j["tree_size"].get<std::uint64_t>(), *root};
}

void write_state(const std::string& path, const han::chain::TrustedCheckpoint& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << json{{"tree_size", c.tree_size}, {"root_hash", c.root_hash.hex()}}.dump(2) << "\n";
    if (!out) throw ExitError{2, "--state " + path + ": cannot write"};
  }
  std::filesystem::rename(tmp, path);  // a crash leaves the old state or the new, never half
}

void print(const han::chain::AuditReport& r, bool as_json) {
  if (as_json) {
    json findings = json::array();
    for (const auto& f : r.findings) findings.push_back({{"kind", f.kind}, {"where", f.where}, {"detail", f.detail}});
    std::cout << json{{"ok", r.ok()}, {"entries", r.entries}, {"checkpoints", r.checkpoints}, {"anchors", r.anchors},
                      {"unanchored_checkpoints", r.unanchored_checkpoints}, {"findings", findings}}
                     .dump(2)
              << "\n";
    return;
  }
  for (const auto& f : r.findings) std::cout << "DRIFT " << f.kind << " at " << f.where << ": " << f.detail << "\n";
  std::cout << "audit: " << r.entries << " entries, " << r.checkpoints << " checkpoints, " << r.anchors
            << " on-chain anchors (" << r.unanchored_checkpoints << " checkpoints not anchored): "
            << (r.ok() ? "reconciled" : std::to_string(r.findings.size()) + " discrepancies") << "\n";
}

void run_audit(const AuditCli& o) {
  if (o.rpc.empty() != o.registry.empty()) throw ExitError{2, "--rpc and --registry go together"};
  han::chain::AuditOptions opts;
  if (o.db.empty() == o.gateway.empty()) throw ExitError{2, "give --db FILE|URI or --gateway URL"};
  opts.db_path = o.db;
  opts.gateway_url = o.gateway;
  opts.oracles = parse_address_list(o.oracles, "--oracles");
  opts.quorum = o.quorum;
  if (!opts.oracles.empty() && o.quorum == 0 && o.rpc.empty())
    throw ExitError{2, "--oracles needs --quorum M (or --rpc and --registry, to read it from ProofRegistry)"};
  opts.last_verified = read_state(o.state);
  std::optional<han::chain::RpcClient> rpc;
  if (!o.rpc.empty()) {
    rpc.emplace(take(han::chain::RpcClient::connect(o.rpc), 2));
    opts.rpc = &*rpc;
    opts.proof_registry = take(han::Address::parse(o.registry), 2, "--registry");
  }
  opts.progress = [](std::uint64_t done, std::uint64_t total) {
    if (done == total || done % 1000 == 0) std::cerr << "\raudit: entries " << done << "/" << total << std::flush;
    if (done == total) std::cerr << "\n";
  };
  const auto report = take(han::chain::audit(opts), 2);
  print(report, o.json_out);
  if (!report.ok()) throw ExitError{1, "audit: the log does not reconcile"};
  if (!o.state.empty() && report.newest_verified) write_state(o.state, *report.newest_verified);
}

}  // namespace

void register_audit_commands(CLI::App& app) {
  auto o = std::make_shared<AuditCli>();
  auto* cmd = app.add_subcommand("audit", "Reconcile a registry with the oracle set and the on-chain anchors");
  cmd->add_option("--db", o->db, "Registry database file or postgresql:// URI");
  cmd->add_option("--gateway", o->gateway, "A running gateway (http://HOST:PORT): entries and checkpoints over HTTP");
  cmd->add_option("--rpc", o->rpc, "JSON-RPC URL of the chain node (with --registry)");
  cmd->add_option("--registry", o->registry, "ProofRegistry address (0x…)");
  cmd->add_option("--oracles", o->oracles, "Oracle addresses, comma-separated (default: ProofRegistry's set)");
  cmd->add_option("--quorum", o->quorum, "Distinct oracle signatures required (default: ProofRegistry's)");
  cmd->add_option("--state", o->state, "File keeping the last verified checkpoint (read, then updated on success)");
  cmd->add_flag("--json", o->json_out, "Print the report as JSON");
  cmd->callback([o] { run_audit(*o); });
}

}  // namespace hanctl
