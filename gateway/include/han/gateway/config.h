// The gateway's configuration: one TOML file (config/gateway.toml), environment overrides
// (HAN_<SECTION>_<KEY>, e.g. HAN_SERVER_LISTEN), every key checked; an unknown or invalid key refuses
// to start naming it (`config_invalid`, field = "section.key").
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "han/eip712/result.h"
#include "han/registry/config.h"

namespace han::gateway {

/// [server]: transport, auth limits, queue, checkpoints.
struct ServerConfig {
  std::string listen = "127.0.0.1:8740";      ///< HOST:PORT
  unsigned io_threads = 2;
  unsigned validator_workers = 0;             ///< 0 = one per core
  std::size_t max_body_bytes = 8u << 20;      ///< 413 above
  std::size_t max_header_bytes = 16u << 10;
  unsigned read_timeout_ms = 15000;           ///< a slow client is dropped (the body; writing an answer)
  unsigned header_timeout_ms = 5000;          ///< from the connection or the last answer to a whole header
  unsigned max_connections = 256;             ///< open connections; more are answered 503 and closed
  unsigned max_connections_per_ip = 32;       ///< open connections of one client address; more: 429, closed
  unsigned queue_capacity = 32;               ///< validation jobs waiting, all keys together (503 above)
  unsigned queue_per_key = 4;                 ///< jobs waiting or running per API key (429 above)
  double rate_per_s = 50;                     ///< token bucket per API key
  unsigned rate_burst = 100;
  std::uint64_t checkpoint_interval_s = 10;   ///< when the log grew; at least daily regardless
};

/// [episodes]: SPEC §2 step 1 and step 3 bounds.
struct EpisodeLimits {
  double max_duration_s = 300;
  std::size_t max_embedding_dim = 4096;
  std::uint64_t max_capture_age_s = 7 * 86400;
  std::uint64_t max_future_skew_s = 300;
};

/// [quality]: Eq. 3, 4–5, 6 and the Eq. 1 factors besides m(band).
struct QualityConfig {
  std::map<std::string, double> score_weights{{"V1", 1.0}};  ///< w_k of Eq. 3, sum 1
  double lambda0 = 0.7, lambda1 = 0.2, lambda2 = 0.1;         ///< Eq. 6, sum 1
  double novelty_alpha = 1.0;                                  ///< α of Eq. 5
  std::map<std::string, double> task_weights;                  ///< w(task); others get default
  double default_task_weight = 1.0;
  double diversity_gain = 0.0;                                 ///< α(Δ) = 1 + gain·Δ
  double near_duplicate_below = 0.01;                          ///< N below this: recorded as near duplicate
  unsigned ann_m = 16;                                         ///< hnswlib graph degree
  unsigned ann_ef_construction = 200;                          ///< hnswlib build beam
  unsigned ann_ef_search = 64;                                 ///< hnswlib query beam
};

/// One co-signer the leader asks (a `hanctl serve --cosigner` node).
struct CosignerEndpoint {
  std::string url;       ///< http://HOST:PORT
  std::string key_file;  ///< owner-only file holding the co-signer's API key (role ingest) for this leader
};

/// [quorum] (SPEC §3.3): m of n oracle keys on separate nodes. m = 1 and no oracles: this node's key alone.
struct QuorumConfig {
  std::size_t m = 1;                        ///< distinct oracle signatures an attestation or checkpoint needs
  std::vector<Address> oracles;             ///< the registered oracle set (this node's address included)
  std::vector<CosignerEndpoint> cosigners;  ///< the leader's co-signers, asked in parallel
  unsigned timeout_ms = 60000;              ///< the leader waits this long for the co-signers' answers (their gate runs)
  std::uint64_t max_skew_s = 300;           ///< a co-signer refuses a leader timestamp further from its clock
  /// Log entries per co-sign request: the leader sends a larger gap in pages of this many, a co-signer
  /// refuses more (413 too_many_entries), so neither side holds more than a page (≈ 68 bytes an entry).
  std::uint64_t page_entries = 4096;
};

/// [chain] (SPEC §8, docs/chain.md "Anchoring from serve"): `hanctl serve` anchors the newest signed
/// LogCheckpoint on ProofRegistry by itself. Off by default: the embedded default start needs no node.
struct ChainConfig {
  bool enabled = false;
  std::string rpc_url;                     ///< http://HOST:PORT[/PATH] of the chain node
  Address proof_registry;                  ///< zero: [domain].verifying_contract (it must equal it otherwise)
  std::string keystore;                    ///< the sender's V3 keystore (pays for the transactions; mode 0600/0400)
  std::string password_file;               ///< its password file (mode 0600/0400)
  std::uint64_t anchor_interval_s = 3600;  ///< how often the newest checkpoint is anchored when not yet anchored
  std::uint64_t confirmations = 2;         ///< blocks deep before a publication is confirmed (1 = mined)
  std::uint64_t resend_after_s = 30;       ///< without a receipt this long: a fee-bumped replacement
  unsigned rpc_timeout_ms = 10000;         ///< each JSON-RPC call (a stop waits for a step: a few such calls)
};

/// The gateway's registry defaults: base capacity > 0, so a fresh contributor's submissions are eligible.
inline registry::RegistryConfig default_registry_config() {
  registry::RegistryConfig c;
  c.ledger.base_capacity = 100;
  return c;
}

struct GatewayConfig {
  bool development = true;               ///< allows the zero verifyingContract; a dev key made at first run
  registry::RegistryConfig registry = default_registry_config();  ///< [domain], [ledger]
  ServerConfig server;
  EpisodeLimits episodes;
  QualityConfig quality;
  std::string robot = "unitree_g1";      ///< [gate] robot name (robots/<name>/)
  std::string gate_config_path;          ///< [gate] path of gate.json (default HAN_CONFIG_DIR/gate.json)
  std::string robots_dir;                ///< [gate] robots folder (default the project's robots/)
  QuorumConfig quorum;                   ///< [quorum]
  ChainConfig chain;                     ///< [chain]
};

/// Reads `path` (the default file when empty), then the environment overrides.
Result<GatewayConfig> load_gateway_config(const std::string& path = {});
/// The same from TOML text and an explicit environment (name → value; only HAN_<SECTION>_<KEY> of a
/// known section is read). `source` names the text in errors.
Result<GatewayConfig> parse_gateway_config(std::string_view toml_text, const std::map<std::string, std::string>& env,
                                           std::string_view source = "config");
/// HAN_CONFIG_DIR/gateway.toml.
std::string default_gateway_config_path();
/// Fails (`config_invalid` naming the key) unless the values can hold together: weights summing to 1,
/// the ledger rules, a non-zero verifyingContract outside development mode, positive limits, and with
/// chain.enabled an RPC URL, the sender's key files and the ProofRegistry of the domain.
Status check_gateway_config(const GatewayConfig& c);

}  // namespace han::gateway
