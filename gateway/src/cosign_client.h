// Internal: the quorum leader's side of co-signing (SPEC §3.3). It sends each co-signer the episode and the
// proposed attestation (POST /v1/cosign/attestation), or a reserved checkpoint with the log entries it
// covers (POST /v1/cosign/checkpoint, a gap beyond quorum.page_entries first in pages to POST
// /v1/cosign/entries), all in parallel, each bounded by quorum.timeout_ms, and keeps only
// the answers that count: a valid signature over the leader's digest from a member of the oracle set, not
// the leader's own, not repeated. The leader adds its own signature only when the quorum is reached, so no
// signature of an unrecorded digest leaves this process.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/gateway/config.h"
#include "han/gateway/key_files.h"
#include "han/registry/quorum.h"
#include "han/registry/registry.h"

namespace han::chain {
struct HttpResponse;  // han/chain/http_client.h (han::chain, private to han::gateway)
}

namespace han::gateway {

class OracleSigner;

/// What the co-signers answered: the co-signatures that count, and why each other one does not.
struct Collected {
  std::vector<Signature> signatures;
  std::vector<std::string> refusals;  ///< "URL: code (detail)", one per co-signer that gave nothing
};

class CosignClient {
 public:
  /// Reads every co-signer's key file; `own` (this leader's address) must be in the oracle set.
  static Result<std::shared_ptr<CosignClient>> create(const QuorumConfig& quorum, const Address& own);

  const registry::OracleSet& oracles() const { return set_; }

  /// Asks for co-signatures of an attestation (`typed_data`, `digest`) of the episode `request`, whose
  /// device `device_binding` ({typedData, signature}, contributor-signed) binds.
  Collected attestation(const nlohmann::json& request, const nlohmann::json& device_binding,
                        const nlohmann::json& typed_data, const Bytes32& digest, std::optional<double> novelty) const;
  /// Asks for co-signatures of a reserved checkpoint; the entries come from `reg`.
  Collected checkpoint(const registry::StoredCheckpoint& c, const eip712::Domain& domain,
                       const registry::Registry& reg) const;

  /// The co-signatures plus the leader's own when they reach m; else `quorum_not_met` naming each refusal
  /// (and nothing signed).
  Result<std::vector<Signature>> complete(Collected collected, const OracleSigner& own, const Bytes32& digest) const;

 private:
  struct Peer {
    std::string url;
    std::string key;
  };
  CosignClient(registry::OracleSet set, Address own, std::vector<Peer> peers, unsigned timeout_ms,
               std::uint64_t page_entries);
  struct CatchUp;  // cosign_client.cpp: one co-signer's position during one checkpoint request
  struct Known {
    std::uint64_t size = 0;  ///< the log size it holds
    std::uint64_t page = 0;  ///< the entries per request it takes (0: page_entries)
  };
  using Deadline = std::chrono::steady_clock::time_point;
  /// One co-signer's answer: its signature when it counts, else the refusal text.
  /// `refusal_body`, when given, receives the JSON of a refusal (entries_missing says how much it holds).
  std::variant<Signature, std::string> ask(const Peer& peer, const std::string& path, const nlohmann::json& body,
                                           const Bytes32& digest, Deadline deadline,
                                           nlohmann::json* refusal_body = nullptr) const;
  /// One POST with the peer's key, bounded by what is left until `deadline`.
  Result<chain::HttpResponse> post(const Peer& peer, const std::string& path, const nlohmann::json& body,
                                   Deadline deadline) const;
  std::variant<Signature, std::string> ask_checkpoint(const Peer& peer, const registry::StoredCheckpoint& c,
                                                      const nlohmann::json& typed_data,
                                                      const registry::Registry& reg) const;
  std::string push_pages(const Peer& peer, const registry::StoredCheckpoint& c, const nlohmann::json& typed_data,
                         const registry::Registry& reg, CatchUp& at, nlohmann::json& refused) const;
  std::variant<std::uint64_t, std::string> push_page(const Peer& peer, const registry::StoredCheckpoint& c,
                                                     const nlohmann::json& typed_data, const registry::Registry& reg,
                                                     const CatchUp& at, nlohmann::json& refused) const;
  std::variant<Signature, std::string> propose_checkpoint(const Peer& peer, const registry::StoredCheckpoint& c,
                                                          const nlohmann::json& typed_data,
                                                          const registry::Registry& reg, const CatchUp& at,
                                                          nlohmann::json& refused) const;
  Known known(const Peer& peer, std::uint64_t tree) const;
  void remember(const Peer& peer, std::uint64_t size, std::uint64_t page) const;
  /// Runs `one` for every peer in parallel; keeps the distinct counting signatures, in peer order.
  Collected gather(const Bytes32& digest,
                   const std::function<std::variant<Signature, std::string>(const Peer&)>& one) const;

  registry::OracleSet set_;
  Address own_;
  std::vector<Peer> peers_;
  unsigned timeout_ms_;
  std::uint64_t page_entries_;  ///< quorum.page_entries: the most entries one request carries
  mutable std::mutex mu_;
  mutable std::map<std::string, Known> known_;  ///< per co-signer, in memory (from 0 after a restart)
};

}  // namespace han::gateway
