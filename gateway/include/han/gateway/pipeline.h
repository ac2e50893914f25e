// SPEC §2 in one place: one episode from request JSON to answer. The HTTP server, hanctl and the tests
// all call this; nothing else orchestrates the libraries.
//
// Thread-safe: submit/validate may run on many worker threads at once (the gate runs on the calling
// thread, outside any transaction). Signatures leave only after the signing record reserved the digest.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/gateway/answer.h"
#include "han/gateway/config.h"
#include "han/registry/registry.h"
#include "han/validator/gate.h"

namespace han::gateway {

class OracleSigner;  // signer.h: the oracle key(s); counts its signatures (tests read the count)
class CosignClient;  // cosign_client.h (internal): a quorum leader's calls to its co-signers

/// Unix seconds; injectable for tests.
using Clock = std::function<std::uint64_t()>;

struct PipelineDeps {
  GatewayConfig config;
  std::shared_ptr<registry::Registry> registry;
  std::shared_ptr<const validator::Gate> gate;
  std::shared_ptr<OracleSigner> signer;
  Clock clock;  ///< empty = system clock
};

/// How this node takes part in a quorum (SPEC §3.3); empty: it signs alone. open_gateway fills it.
struct QuorumRole {
  /// Quorum leader (config [quorum] with co-signers): asks them before anything is signed or recorded.
  std::shared_ptr<const CosignClient> cosigners;
  /// Co-signer mode (`hanctl serve --cosigner`): its copy of the leader's log leaves; empty = not one.
  std::string cosign_log_path;
};

class Pipeline {
 public:
  static Result<std::unique_ptr<Pipeline>> create(PipelineDeps deps, QuorumRole quorum = {});
  ~Pipeline();

  /// POST /v1/episodes: 201 {typedData, signatures, digest, logIndex, inclusionProof, band, metrics};
  /// 200 with the same body for a known episode; 422 {error:"rejected", reasons}; 4xx {error, detail, field}.
  Answer submit_episode(const nlohmann::json& request) const;
  /// POST /v1/validate: the gate's numbers and band, no attestation, nothing recorded.
  Answer validate_episode(const nlohmann::json& request) const;
  /// GET /v1/attestations/{episodeHash}: the submit body, proof against the newest checkpoint; 404 unknown.
  Answer attestation(std::string_view episode_hash_hex) const;
  /// GET /v1/log/checkpoint: {typedData, signatures, digest, treeSize, rootHash}; 404 before the first.
  Answer latest_checkpoint() const;
  /// POST /v1/log/checkpoint and the timer: reserve, then sign, a checkpoint of the current tree
  /// (co-signed by m oracles in quorum mode, or 503 quorum_not_met and nothing stored).
  Answer make_checkpoint() const;

  // Co-signer mode (docs/chain.md "Quorum"): the leader's proposals, checked against this node's own gate,
  // signing record and copy of the log; 200 {signature, signer, digest} or a refusal naming what differs.
  /// POST /v1/cosign/attestation {episode, attestation, digest, novelty}.
  Answer cosign_attestation(const nlohmann::json& request) const;
  /// POST /v1/cosign/checkpoint {checkpoint, digest, start, entries}: the entries reach treeSize.
  Answer cosign_checkpoint(const nlohmann::json& request) const;
  /// POST /v1/cosign/entries {checkpoint, digest, start, entries, consistency}: one page of a larger gap,
  /// stored once proven a prefix of the checkpoint's tree; 200 {holds, treeSize}, nothing signed.
  Answer cosign_entries(const nlohmann::json& request) const;
  bool is_cosigner() const;

  const registry::Registry& registry() const;
  const validator::Gate& gate() const;
  const GatewayConfig& config() const;
  const OracleSigner& signer() const;

  struct Impl;  ///< internal (gateway/src)

 private:
  explicit Pipeline(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The HTTP status of a library error code (400 bad input, 401/403 provenance, 404, 409 signing
/// conflict, 503 busy, 500 anything internal).
int status_for(const Error& e);

/// Everything `hanctl serve` and `hanctl demo` need from a data dir. The state lives in a private
/// subfolder DIR/han-gateway (created 0700; an existing one must be a folder of ours with no group or
/// other access — nothing existing is ever chmod-ed). On first run it creates the SQLite file and, in
/// development mode, a development keystore (0600) and its password file (0600), and says so in `notes`.
/// Outside development mode the keystore and password file must already be there.
struct GatewayPaths {
  std::string private_dir, database, keystore, password;
  std::string cosign_log;  ///< co-signer mode: its copy of the leader's log leaves
};
GatewayPaths gateway_paths(const std::string& data_dir);

struct GatewayHandle {
  std::shared_ptr<registry::Registry> registry;
  std::shared_ptr<const validator::Gate> gate;
  std::shared_ptr<OracleSigner> signer;
  std::unique_ptr<Pipeline> pipeline;
  std::string oracle_address;  ///< EIP-55
  std::vector<std::string> notes;
  GatewayPaths paths;
};
/// `cosigner`: `hanctl serve --cosigner` (own key, gate and signing record; signs only what it re-derived).
/// Otherwise a quorum config with co-signers makes this node their leader.
/// With `cosigner`, chain.enabled is refused (`config_invalid`, field chain.enabled): a co-signer never anchors.
/// `database`: the registry location when not the SQLite file in DIR — a `postgresql://…` URI that
/// several instances share (each with its own DIR holding the same keystore). The database pins the
/// domain, ledger config and oracle key: an instance with another is refused.
Result<GatewayHandle> open_gateway(const std::string& data_dir, const GatewayConfig& config, bool cosigner = false,
                                   const std::string& database = {});

}  // namespace han::gateway
