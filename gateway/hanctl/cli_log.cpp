// hanctl log root|prove|verify and hanctl db check: the auditor's view of a registry database file.
#include <charconv>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "key_files.h"
#include "han/eip712/uint256.h"
#include "han/gateway/config.h"
#include "han/gateway/log_json.h"
#include "han/registry/integrity.h"
#include "han/registry/merkle.h"
#include "han/registry/proof_document.h"
#include "han/registry/registry.h"

namespace hanctl {

namespace {

using han::Bytes;
using han::Bytes32;
using nlohmann::json;
namespace merkle = han::registry::merkle;

std::unique_ptr<han::registry::Registry> open_db(const std::string& path) {
  return take(han::registry::Registry::open_read_only(path), 2);
}

struct Options {
  std::string db;
  std::optional<std::uint64_t> size, index, from, to;
  std::string proof_file, root, root1, root2, acked_file, signer, oracles, config, chain_id, contract;
  std::size_t quorum = 1;
  std::vector<std::string> checkpoints;
};

void print_root(const Options& o) {
  auto reg = open_db(o.db);
  const std::uint64_t size = o.size ? *o.size : take(reg->log_size(), 2);
  std::cout << json{{"tree_size", size}, {"root", take(reg->log_root(size), 2).hex()}}.dump(2) << "\n";
}

void prove(const Options& o) {
  auto reg = open_db(o.db);
  if (o.index) {
    const auto p = take(reg->inclusion_proof(*o.index, o.size), 2);
    // The same document GET /v1/log/proof/inclusion serves (han/gateway/log_json.h).
    std::cout << han::gateway::inclusion_proof_json(p, take(reg->log_root(p.tree_size), 2)).dump(2) << "\n";
    return;
  }
  if (!o.from || !o.to) throw ExitError{2, "give --index I, or --from M --to N"};
  const auto proof = take(reg->consistency_proof(*o.from, *o.to), 2);
  std::cout << han::gateway::consistency_proof_json(*o.from, *o.to, take(reg->log_root(*o.from), 2),
                                                    take(reg->log_root(*o.to), 2), proof)
                   .dump(2)
            << "\n";
}

// The roots the auditor trusts, by tree size: --root/--root1/--root2, and signed checkpoints from --signer.
struct TrustedRoots {
  std::map<std::uint64_t, Bytes32> by_size;
  void add(std::uint64_t size, const Bytes32& root, const std::string& from) {
    auto [it, fresh] = by_size.emplace(size, root);
    if (!fresh && it->second != root) throw ExitError{2, from + " disagrees with another trusted root for size " +
                                                          std::to_string(size)};
  }
  std::optional<Bytes32> at(std::uint64_t size) const {
    auto it = by_size.find(size);
    return it == by_size.end() ? std::nullopt : std::optional<Bytes32>(it->second);
  }
};

Bytes32 root_option(const std::string& hex, const char* flag) {
  auto r = Bytes32::from_hex(hex);
  if (!r) throw ExitError{2, std::string(flag) + " must be 32 bytes of 0x-hex"};
  return *r;
}

// The EIP-712 domain the log's checkpoints are signed under, from one source: the registry's recorded domain
// (--db, what the gateway signs with), the gateway config's [domain] (--config), or --chain-id and --contract
// with SPEC §3's name and version. Never the checkpoint's own: the oracle key may sign for other deployments.
han::eip712::Domain log_domain(const Options& o) {
  const bool explicit_domain = !o.chain_id.empty() || !o.contract.empty();
  if (int(!o.db.empty()) + int(!o.config.empty()) + int(explicit_domain) != 1)
    throw ExitError{2, "--checkpoint needs the log's EIP-712 domain from exactly one of: --db FILE|URI (the "
                       "registry's), --config FILE (the gateway's [domain]), or --chain-id N --contract 0xADDRESS"};
  if (!o.db.empty()) return open_db(o.db)->config().domain;
  if (!o.config.empty()) return take(han::gateway::load_gateway_config(o.config), 2, "--config").registry.domain;
  if (o.chain_id.empty() || o.contract.empty())
    throw ExitError{2, "--chain-id and --contract go together (the log's EIP-712 domain)"};
  han::eip712::Domain d;
  d.chain_id = take(han::parse_uint256_decimal(o.chain_id), 2, "--chain-id");
  d.verifying_contract = take(han::Address::parse(o.contract), 2, "--contract");
  return d;
}

TrustedRoots trusted_roots(const Options& o, std::uint64_t size_a, std::uint64_t size_b) {
  TrustedRoots t;
  if (!o.root.empty()) t.add(size_a, root_option(o.root, "--root"), "--root");
  if (!o.root1.empty()) t.add(size_a, root_option(o.root1, "--root1"), "--root1");
  if (!o.root2.empty()) t.add(size_b, root_option(o.root2, "--root2"), "--root2");
  if (o.checkpoints.empty()) return t;
  if (o.signer.empty() == o.oracles.empty())
    throw ExitError{2, "--checkpoint needs --signer (the oracle you trust) or --oracles A,B,C --quorum M"};
  std::optional<han::Address> signer;
  if (!o.signer.empty()) {
    auto s = han::Address::parse(o.signer);
    if (!s) throw ExitError{2, "--signer: " + describe(s.error())};
    signer = *s;
  }
  const han::registry::OracleSet set{parse_address_list(o.oracles, "--oracles"), o.quorum};
  if (!signer) {
    take(han::registry::check_oracle_set(set), 2, "--oracles/--quorum");
  }
  const han::eip712::Domain domain = log_domain(o);
  for (const auto& file : o.checkpoints) {
    const auto cp = take(signer ? han::registry::verify_checkpoint_document(read_input(file), *signer, domain)
                                : han::registry::verify_checkpoint_document(read_input(file), set, domain),
                         1);
    t.add(cp.tree_size, cp.root, file);
  }
  return t;
}

// A proof only means something against a root the auditor already trusts: never the document's own.
han::Status verify_doc(const Options& o, const han::registry::InclusionProofDocument& p) {
  if (!o.root1.empty() || !o.root2.empty()) throw ExitError{2, "an inclusion proof takes --root, not --root1/--root2"};
  const auto root = trusted_roots(o, p.tree_size, p.tree_size).at(p.tree_size);
  if (!root)
    throw ExitError{2, "no trusted root for tree size " + std::to_string(p.tree_size) +
                           ": give --root, or --checkpoint FILE --signer ADDRESS for that size"};
  return merkle::verify_inclusion(p.leaf_index, p.tree_size, p.leaf_hash.view(), p.proof, root->view());
}

han::Status verify_doc(const Options& o, const han::registry::ConsistencyProofDocument& p) {
  if (!o.root.empty()) throw ExitError{2, "a consistency proof takes --root1/--root2, not --root"};
  const TrustedRoots t = trusted_roots(o, p.size1, p.size2);
  const auto root1 = t.at(p.size1), root2 = t.at(p.size2);
  if (!root1 || !root2)
    throw ExitError{2, "a consistency proof needs trusted roots for both sizes " + std::to_string(p.size1) + " and " +
                           std::to_string(p.size2) + ": give --root1 and --root2, or signed --checkpoint files"};
  return merkle::verify_consistency(p.size1, p.size2, p.proof, root1->view(), root2->view());
}

void verify(const Options& o) {
  const auto doc = take(han::registry::parse_proof_document(read_input(o.proof_file)), 2);
  take(std::visit([&](const auto& p) { return verify_doc(o, p); }, doc), 1);
  std::cout << "ok\n";
}

// "INDEX 0xHASH": a decimal index, one run of blanks, a 32-byte hash, nothing else.
std::optional<han::registry::AckedAppend> parse_acked_line(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
  const auto gap = line.find_first_of(" \t");
  if (gap == std::string_view::npos) return std::nullopt;
  std::string_view digits = line.substr(0, gap), hash = line.substr(line.find_first_not_of(" \t", gap));
  std::uint64_t index = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  auto h = Bytes32::from_hex(hash);
  if (!h) return std::nullopt;
  return han::registry::AckedAppend{index, *h};
}

std::vector<han::registry::AckedAppend> read_acked(const std::string& path) {
  std::vector<han::registry::AckedAppend> out;
  if (path.empty()) return out;
  std::ifstream in(path);
  if (!in) throw ExitError{2, "cannot read " + path};
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto acked = parse_acked_line(line);
    // The line itself is not echoed: it may be anything, and the auditor has the file.
    if (!acked) throw ExitError{2, path + " line " + std::to_string(n) + ": expected 'INDEX 0xEPISODEHASH'"};
    out.push_back(*acked);
  }
  if (in.bad()) throw ExitError{2, "cannot read " + path};
  return out;
}

void db_check(const Options& o) {
  const auto report = take(han::registry::check_integrity(o.db, read_acked(o.acked_file)), 2);
  for (const auto& f : report.failures) std::cerr << "FAIL " << f << "\n";
  if (!report.ok()) throw ExitError{1, std::to_string(report.failures.size()) + " check(s) failed"};
  std::cout << "ok: log size " << report.log_size << ", all checks passed\n";
}

}  // namespace

void register_log_commands(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  auto* log = app.add_subcommand("log", "Read and verify the verifiable log (RFC 6962)");
  log->require_subcommand(1);

  auto* root = log->add_subcommand("root", "Print the log root at the current or a past size");
  root->add_option("--db", opts->db, "Registry database file or postgresql:// URI")->required();
  root->add_option("--size", opts->size, "Tree size (default: current)");
  root->callback([opts] { print_root(*opts); });

  auto* prove_cmd = log->add_subcommand("prove", "Print an inclusion (--index) or consistency (--from/--to) proof");
  prove_cmd->add_option("--db", opts->db, "Registry database file or postgresql:// URI")->required();
  auto* index = prove_cmd->add_option("--index", opts->index, "Leaf index (0-based)");
  prove_cmd->add_option("--size", opts->size, "Tree size for the inclusion proof (default: current)")->needs(index);
  auto* from = prove_cmd->add_option("--from", opts->from, "Old tree size")->excludes(index);
  prove_cmd->add_option("--to", opts->to, "New tree size")->needs(from);
  prove_cmd->callback([opts] { prove(*opts); });

  auto* verify_cmd = log->add_subcommand("verify", "Verify a proof document (from `log prove`) against roots");
  verify_cmd->add_option("--proof", opts->proof_file, "Proof JSON file")->required();
  verify_cmd->add_option("--root", opts->root, "Trusted root for an inclusion proof (the document's own is never used)");
  verify_cmd->add_option("--root1", opts->root1, "Trusted old root for a consistency proof");
  verify_cmd->add_option("--root2", opts->root2, "Trusted new root for a consistency proof");
  verify_cmd->add_option("--checkpoint", opts->checkpoints,
                         "Signed LogCheckpoint as the gateway serves it ({typedData, signatures} or {typedData, signature}), giving a trusted root (repeatable)");
  verify_cmd->add_option("--signer", opts->signer, "Oracle address whose checkpoint signatures you trust");
  verify_cmd->add_option("--oracles", opts->oracles,
                         "Oracle set (comma-separated): each checkpoint needs --quorum distinct signers of it");
  verify_cmd->add_option("--quorum", opts->quorum, "Distinct oracle signatures a checkpoint needs (with --oracles)")
      ->capture_default_str();
  // A --checkpoint is trusted only under the log's own domain, from exactly one of these (never the document's).
  verify_cmd->add_option("--db", opts->db,
                         "With --checkpoint: the registry (file or postgresql:// URI) whose domain it must have");
  verify_cmd->add_option("--config", opts->config,
                         "With --checkpoint: the gateway config (TOML) whose [domain] it must have");
  verify_cmd->add_option("--chain-id", opts->chain_id, "With --checkpoint and --contract: the domain's chainId");
  verify_cmd->add_option("--contract", opts->contract, "With --checkpoint and --chain-id: the domain's verifyingContract");
  verify_cmd->callback([opts] { verify(*opts); });

  auto* db = app.add_subcommand("db", "Registry database maintenance");
  db->require_subcommand(1);
  auto* check = db->add_subcommand("check", "Check a registry database's integrity (exit 1 on any failure)");
  check->add_option("--db", opts->db, "Registry database file or postgresql:// URI")->required();
  check->add_option("--acked", opts->acked_file, "File of acknowledged appends, lines 'INDEX 0xEPISODEHASH'");
  check->callback([opts] { db_check(*opts); });
}

}  // namespace hanctl
