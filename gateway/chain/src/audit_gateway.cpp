// The auditor's input from a running gateway (`hanctl audit --gateway URL`): the domain from /healthz,
// every leaf with its attestation (GET /v1/log/entries?attestations=true), every signed checkpoint
// (GET /v1/log/checkpoints), and the served consistency proof between successive checkpoints, verified
// against their signed roots. Nothing served is trusted: audit.cpp recomputes every digest and root.
#include <nlohmann/json.hpp>

#include "han/eip712/json_strict.h"
#include "audit_input.h"
#include "han/chain/http_client.h"
#include "han/eip712/uint256.h"
#include "han/registry/merkle.h"

namespace han::chain {

namespace {

using nlohmann::json;

constexpr std::uint64_t kPage = 1000;

Result<json> get_json(const HttpUrl& server, const std::string& path) {
  HttpRequest req;
  req.target = (server.target == "/" ? "" : server.target) + path;
  auto res = http_request(server, req);
  if (!res) return res.error();
  json body = eip712::parse_peer_json(res->body);
  if (res->status != 200 || body.is_discarded())
    return make_error("gateway_http_status", "GET " + path + " answered HTTP " + std::to_string(res->status), "gateway");
  return body;
}

Result<std::vector<Signature>> signatures_of(const json& doc, const std::string& where) {
  std::vector<Signature> out;
  if (!doc.contains("signatures") || !doc["signatures"].is_array())
    return make_error("invalid_document", where + " has no signatures", "signatures");
  for (const auto& s : doc["signatures"]) {
    auto sig = Signature::from_hex(s.is_string() ? s.get<std::string>() : std::string());
    if (!sig) return make_error("invalid_document", where + ": a malformed signature", "signatures");
    out.push_back(*sig);
  }
  return out;
}

Result<eip712::Domain> domain_of(const HttpUrl& server) {
  auto health = get_json(server, "/healthz");
  if (!health) return health.error();
  const json& dj = (*health)["domain"];
  eip712::Domain out;
  if (!dj.is_object() || !dj.contains("chainId") || !dj.contains("verifyingContract"))
    return make_error("invalid_document", "/healthz has no domain", "domain");
  out.name = dj.value("name", out.name);
  out.version = dj.value("version", out.version);
  auto chain_id = dj["chainId"].is_number_unsigned() ? Result<uint256>(uint256(dj["chainId"].get<std::uint64_t>()))
                                                     : parse_uint256_decimal(dj["chainId"].is_string() ? dj["chainId"].get<std::string>() : "");
  auto contract = Address::parse(dj["verifyingContract"].is_string() ? dj["verifyingContract"].get<std::string>() : "");
  if (!chain_id || !contract) return make_error("invalid_document", "/healthz: a malformed domain", "domain");
  out.chain_id = *chain_id;
  out.verifying_contract = *contract;
  return out;
}

// One served entry: its leaf digest and the attestation, read strictly under the gateway's domain.
void read_entry(const json& e, std::uint64_t index, AuditInput& in) {
  const std::string where = "entry " + std::to_string(index);
  AuditedEntry entry;
  auto d = Bytes32::from_hex(e.value("digest", ""));
  if (!d || e.value("index", UINT64_MAX) != index) {
    in.findings.push_back({"integrity", where, "the gateway served a malformed or misplaced entry"});
  }
  if (d) entry.digest = *d;
  if (e.contains("attestation") && e["attestation"].is_object()) {
    const json& a = e["attestation"];
    auto att = eip712::motion_attestation_from_typed_data(a.value("typedData", json::object()), in.domain);
    auto sigs = signatures_of(a, where);
    if (!att) in.findings.push_back({"integrity", where, "served attestation: " + att.error().code + " at " + att.error().field});
    if (!sigs) in.findings.push_back({"integrity", where, sigs.error().detail});
    if (att) entry.attestation = *att;
    entry.unreadable = !att;
    if (sigs) entry.signatures = *sigs;
  }
  in.entries.push_back(std::move(entry));
}

Status read_entries(const HttpUrl& server, AuditInput& in, const Progress& progress) {
  std::uint64_t size = 1;
  for (std::uint64_t start = 0; start < size; start += kPage) {
    auto page = get_json(server, "/v1/log/entries?attestations=true&start=" + std::to_string(start) +
                                     "&count=" + std::to_string(kPage));
    if (!page) return page.error();
    size = page->value("treeSize", std::uint64_t{0});
    for (const auto& e : (*page)["entries"]) {
      read_entry(e, in.entries.size(), in);
      if (progress) progress(in.entries.size(), size);
    }
    if ((*page)["entries"].empty()) break;
  }
  return ok_status();
}

Status read_checkpoints(const HttpUrl& server, AuditInput& in) {
  std::uint64_t total = 1;
  for (std::uint64_t start = 0; start < total; start += kPage) {
    auto page = get_json(server, "/v1/log/checkpoints?start=" + std::to_string(start) + "&count=" + std::to_string(kPage));
    if (!page) return page.error();
    total = page->value("total", std::uint64_t{0});
    for (const auto& c : (*page)["checkpoints"]) {
      auto cp = eip712::log_checkpoint_from_typed_data(c.value("typedData", json::object()), in.domain);
      auto sigs = signatures_of(c, "checkpoint");
      if (!cp || !sigs) {
        in.findings.push_back({"integrity", "checkpoint " + c.value("treeSize", json()).dump(), "a malformed checkpoint document"});
        continue;
      }
      registry::StoredCheckpoint s;
      s.checkpoint = *cp;
      s.digest = eip712::digest(*cp, in.domain);
      s.signatures = *sigs;
      in.checkpoints.push_back(std::move(s));
    }
    if ((*page)["checkpoints"].empty()) break;
  }
  return ok_status();
}

// The served proof between successive checkpoints must lead from one signed root to the next.
Status check_consistency(const HttpUrl& server, AuditInput& in) {
  for (std::size_t i = 1; i < in.checkpoints.size(); ++i) {
    const auto& a = in.checkpoints[i - 1].checkpoint;
    const auto& b = in.checkpoints[i].checkpoint;
    if (a.tree_size == 0 || a.tree_size >= b.tree_size) continue;
    const std::string where = "checkpoints " + std::to_string(a.tree_size) + " → " + std::to_string(b.tree_size);
    auto proof = get_json(server, "/v1/log/proof/consistency?from=" + std::to_string(a.tree_size) +
                                      "&to=" + std::to_string(b.tree_size));
    std::vector<Bytes> hashes;
    for (const auto& h : proof ? (*proof)["proof"] : json::array()) {
      auto x = from_hex(h.is_string() ? h.get<std::string>() : std::string());
      if (x) hashes.push_back(*x);
    }
    auto ok = proof ? registry::merkle::verify_consistency(a.tree_size, b.tree_size, hashes, a.root_hash.view(), b.root_hash.view())
                    : Status(proof.error());
    if (!ok) in.findings.push_back({"fork", where, "no valid consistency proof between the signed roots (" + ok.error().detail + ")"});
  }
  return ok_status();
}

}  // namespace

Result<AuditInput> read_audit_gateway(const std::string& url, const Progress& progress) {
  auto server = parse_http_url(url);
  if (!server) return make_error("invalid_url", "--gateway must be http://HOST:PORT", "gateway");
  AuditInput in;
  auto domain = domain_of(*server);
  if (!domain) return domain.error();
  in.domain = *domain;
  if (auto s = read_entries(*server, in, progress); !s) return s.error();
  if (auto s = read_checkpoints(*server, in); !s) return s.error();
  if (auto s = check_consistency(*server, in); !s) return s.error();
  return in;
}

}  // namespace han::chain
