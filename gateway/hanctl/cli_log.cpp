// hanctl log root|prove|verify and hanctl db check: the auditor's view of a registry database file.
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "han/registry/integrity.h"
#include "han/registry/merkle.h"
#include "han/registry/registry.h"

namespace hanctl {

namespace {

using han::Bytes;
using han::Bytes32;
using nlohmann::json;
namespace merkle = han::registry::merkle;

[[noreturn]] void fail(int code, const han::Error& e) {
  throw ExitError{code, e.code + (e.field.empty() ? "" : " (" + e.field + ")") + ": " + e.detail};
}

template <typename T>
T take(han::Result<T> r, int code = 2) {
  if (!r) fail(code, r.error());
  return std::move(r).value();
}

std::unique_ptr<han::registry::Registry> open_db(const std::string& path) {
  return take(han::registry::Registry::open_read_only(path));
}

json hashes(const std::vector<Bytes32>& v) {
  json out = json::array();
  for (const auto& h : v) out.push_back(h.hex());
  return out;
}

struct Options {
  std::string db;
  std::optional<std::uint64_t> size, index, from, to;
  std::string proof_file, root, root1, root2, acked_file;
};

void print_root(const Options& o) {
  auto reg = open_db(o.db);
  const std::uint64_t size = o.size ? *o.size : take(reg->log_size());
  std::cout << json{{"tree_size", size}, {"root", take(reg->log_root(size)).hex()}}.dump(2) << "\n";
}

void prove(const Options& o) {
  auto reg = open_db(o.db);
  if (o.index) {
    const auto p = take(reg->inclusion_proof(*o.index, o.size));
    std::cout << json{{"type", "inclusion"}, {"leaf_index", p.index}, {"tree_size", p.tree_size},
                      {"leaf_hash", p.leaf_hash.hex()}, {"root", take(reg->log_root(p.tree_size)).hex()},
                      {"proof", hashes(p.proof)}}
                     .dump(2)
              << "\n";
    return;
  }
  if (!o.from || !o.to) throw ExitError{2, "give --index I, or --from M --to N"};
  const auto proof = take(reg->consistency_proof(*o.from, *o.to));
  std::cout << json{{"type", "consistency"}, {"size1", *o.from}, {"size2", *o.to},
                    {"root1", take(reg->log_root(*o.from)).hex()}, {"root2", take(reg->log_root(*o.to)).hex()},
                    {"proof", hashes(proof)}}
                   .dump(2)
            << "\n";
}

// Hex fields of the proof document, strictly decoded (wrong lengths are left to the verifier to refuse).
Bytes hex_field(const json& doc, const std::string& key, const std::string& override_hex) {
  const std::string text = !override_hex.empty() ? override_hex : doc.value(key, std::string());
  return take(han::from_hex(text));
}

std::vector<Bytes> proof_field(const json& doc) {
  std::vector<Bytes> out;
  for (const auto& p : doc.at("proof")) out.push_back(take(han::from_hex(p.get<std::string>())));
  return out;
}

void verify(const Options& o) {
  std::ifstream in(o.proof_file);
  if (!in) throw ExitError{2, "cannot read " + o.proof_file};
  json doc;
  try {
    doc = json::parse(in);
    const std::string type = doc.at("type");
    han::Status s = han::ok_status();
    if (type == "inclusion") {
      s = merkle::verify_inclusion(doc.at("leaf_index"), doc.at("tree_size"), hex_field(doc, "leaf_hash", ""),
                                   proof_field(doc), hex_field(doc, "root", o.root));
    } else if (type == "consistency") {
      s = merkle::verify_consistency(doc.at("size1"), doc.at("size2"), proof_field(doc), hex_field(doc, "root1", o.root1),
                                     hex_field(doc, "root2", o.root2));
    } else {
      throw ExitError{2, "unknown proof type '" + type + "'"};
    }
    if (!s) fail(1, s.error());
  } catch (const json::exception& e) {
    throw ExitError{2, std::string("proof document: ") + e.what()};
  }
  std::cout << "ok\n";
}

std::vector<han::registry::AckedAppend> read_acked(const std::string& path) {
  std::vector<han::registry::AckedAppend> out;
  if (path.empty()) return out;
  std::ifstream in(path);
  if (!in) throw ExitError{2, "cannot read " + path};
  std::uint64_t index = 0;
  std::string hash;
  while (in >> index >> hash) out.push_back({index, take(Bytes32::from_hex(hash))});
  return out;
}

void db_check(const Options& o) {
  const auto report = take(han::registry::check_integrity(o.db, read_acked(o.acked_file)));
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
  root->add_option("--db", opts->db, "Registry database file")->required();
  root->add_option("--size", opts->size, "Tree size (default: current)");
  root->callback([opts] { print_root(*opts); });

  auto* prove_cmd = log->add_subcommand("prove", "Print an inclusion (--index) or consistency (--from/--to) proof");
  prove_cmd->add_option("--db", opts->db, "Registry database file")->required();
  auto* index = prove_cmd->add_option("--index", opts->index, "Leaf index (0-based)");
  prove_cmd->add_option("--size", opts->size, "Tree size for the inclusion proof (default: current)")->needs(index);
  auto* from = prove_cmd->add_option("--from", opts->from, "Old tree size")->excludes(index);
  prove_cmd->add_option("--to", opts->to, "New tree size")->needs(from);
  prove_cmd->callback([opts] { prove(*opts); });

  auto* verify_cmd = log->add_subcommand("verify", "Verify a proof document (from `log prove`) against roots");
  verify_cmd->add_option("--proof", opts->proof_file, "Proof JSON file")->required();
  verify_cmd->add_option("--root", opts->root, "Trusted root for an inclusion proof (default: the document's)");
  verify_cmd->add_option("--root1", opts->root1, "Trusted old root for a consistency proof");
  verify_cmd->add_option("--root2", opts->root2, "Trusted new root for a consistency proof");
  verify_cmd->callback([opts] { verify(*opts); });

  auto* db = app.add_subcommand("db", "Registry database maintenance");
  db->require_subcommand(1);
  auto* check = db->add_subcommand("check", "Check a registry database's integrity (exit 1 on any failure)");
  check->add_option("--db", opts->db, "Registry database file")->required();
  check->add_option("--acked", opts->acked_file, "File of acknowledged appends, lines 'INDEX 0xEPISODEHASH'");
  check->callback([opts] { db_check(*opts); });
}

}  // namespace hanctl
