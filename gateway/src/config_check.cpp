// check_gateway_config: the values of a loaded config must hold together (SPEC §2 step 6, §6.2, §3).
#include <cmath>

#include "han/chain/http_client.h"
#include "han/gateway/config.h"
#include "han/registry/quorum.h"
#include "han/registry/registry.h"

namespace han::gateway {

namespace {

Error invalid_config(const std::string& name, const std::string& why) {
  return make_error("config_invalid", name + ": " + why, name);
}

bool near_one(double sum) { return std::fabs(sum - 1.0) <= 1e-9; }

Status check_quality(const QualityConfig& q) {
  double sum = 0;
  for (const auto& [k, w] : q.score_weights) {
    if (!(w >= 0 && w <= 1)) return invalid_config("quality.score_weights." + k, "must be in [0, 1]");
    sum += w;
  }
  if (q.score_weights.empty() || !near_one(sum)) return invalid_config("quality.score_weights", "weights must sum to 1");
  if (q.lambda0 < 0 || q.lambda1 < 0 || q.lambda2 < 0 || !near_one(q.lambda0 + q.lambda1 + q.lambda2)) {
    return invalid_config("quality.lambda0", "lambda0 + lambda1 + lambda2 must be 1, each ≥ 0");
  }
  // Finite too (TOML has inf): alpha = inf gives N = NaN for an exact duplicate, gain = inf a NaN factor at
  // diversity 0, and the registry refuses to store a non-finite Q, N or factor.
  auto finite_at_least = [](double x, double lo) { return std::isfinite(x) && x >= lo; };
  if (!(std::isfinite(q.novelty_alpha) && q.novelty_alpha > 0))
    return invalid_config("quality.novelty_alpha", "must be positive and finite");
  for (const auto& [task, w] : q.task_weights) {
    if (!finite_at_least(w, 0)) return invalid_config("quality.task_weights." + task, "must be finite, ≥ 0");
  }
  if (!finite_at_least(q.default_task_weight, 0))
    return invalid_config("quality.default_task_weight", "must be finite, ≥ 0");
  if (!finite_at_least(q.diversity_gain, 0)) return invalid_config("quality.diversity_gain", "must be finite, ≥ 0");
  if (!(q.near_duplicate_below >= 0 && q.near_duplicate_below <= 1)) {
    return invalid_config("quality.near_duplicate_below", "must be in [0, 1]");
  }
  if (q.ann_m < 2 || q.ann_m > 256) return invalid_config("quality.ann_m", "must be in [2, 256]");
  if (q.ann_ef_construction < 1) return invalid_config("quality.ann_ef_construction", "must be ≥ 1");
  if (q.ann_ef_search < 1) return invalid_config("quality.ann_ef_search", "must be ≥ 1");
  return ok_status();
}

Status check_limits(const GatewayConfig& c) {
  const auto& e = c.episodes;
  if (!(e.max_duration_s > 0)) return invalid_config("episodes.max_duration_s", "must be positive");
  if (e.max_embedding_dim < 1) return invalid_config("episodes.max_embedding_dim", "must be ≥ 1");
  if (e.max_capture_age_s < 1) return invalid_config("episodes.max_capture_age_s", "must be ≥ 1");
  if (e.max_future_skew_s > 300) return invalid_config("episodes.max_future_skew_s", "at most 300 s (SPEC §2 step 3)");
  const auto& s = c.server;
  if (s.io_threads < 1) return invalid_config("server.io_threads", "must be ≥ 1");
  if (s.max_body_bytes < 1024) return invalid_config("server.max_body_bytes", "must be ≥ 1024");
  if (s.max_header_bytes < 1024) return invalid_config("server.max_header_bytes", "must be ≥ 1024");
  if (s.read_timeout_ms < 1) return invalid_config("server.read_timeout_ms", "must be ≥ 1");
  // Both may exceed their companions (a config that lowered read_timeout_ms or max_connections still
  // loads): the session applies min(header_timeout_ms, read_timeout_ms), the acceptor both caps.
  if (s.header_timeout_ms < 1) return invalid_config("server.header_timeout_ms", "must be ≥ 1");
  if (s.max_connections < 1) return invalid_config("server.max_connections", "must be ≥ 1");
  if (s.max_connections_per_ip < 1) return invalid_config("server.max_connections_per_ip", "must be ≥ 1");
  if (s.queue_capacity < 1) return invalid_config("server.queue_capacity", "must be ≥ 1");
  if (s.queue_per_key < 1) return invalid_config("server.queue_per_key", "must be ≥ 1");
  if (!(s.rate_per_s > 0)) return invalid_config("server.rate_per_s", "must be positive");
  if (s.rate_burst < 1) return invalid_config("server.rate_burst", "must be ≥ 1");
  if (s.checkpoint_interval_s < 1 || s.checkpoint_interval_s > 86400) {
    return invalid_config("server.checkpoint_interval_s", "must be in [1, 86400] (checkpoints at least daily)");
  }
  if (c.robot.empty()) return invalid_config("gate.robot", "must name a robot");
  return ok_status();
}

// A leader needs m − 1 co-signers it can ask; a co-signer needs only the set (it may be empty there).
Status check_quorum_config(const QuorumConfig& q) {
  if (q.m < 1) return invalid_config("quorum.m", "must be ≥ 1");
  if (q.m > 1 || !q.oracles.empty()) {
    if (auto s = registry::check_oracle_set({q.oracles, q.m}); !s) {
      return invalid_config(s.error().field == "quorum" ? "quorum.m" : "quorum.oracles", s.error().detail);
    }
    if (q.cosigners.size() + 1 < q.m) return invalid_config("quorum.cosigners", "fewer co-signers than m − 1");
  }
  if (q.timeout_ms < 1) return invalid_config("quorum.timeout_ms", "must be ≥ 1");
  if (q.max_skew_s < 1 || q.max_skew_s > 3600) return invalid_config("quorum.max_skew_s", "must be in [1, 3600]");
  // One page is one log read on the leader (registry::kMaxLogEntries) and fits the default body limit.
  if (q.page_entries < 1 || q.page_entries > registry::kMaxLogEntries)
    return invalid_config("quorum.page_entries", "must be in [1, " + std::to_string(registry::kMaxLogEntries) + "]");
  return ok_status();
}

// The numbers always (a typo is caught before anchoring is switched on); the node, the key files and the
// contract only when enabled. The key files themselves are read, with their mode checks, at `serve` start.
Status check_chain_config(const ChainConfig& ch, const eip712::Domain& domain) {
  if (ch.anchor_interval_s < 1 || ch.anchor_interval_s > 86400)
    return invalid_config("chain.anchor_interval_s", "must be in [1, 86400]");
  if (ch.confirmations < 1 || ch.confirmations > 1000) return invalid_config("chain.confirmations", "must be in [1, 1000]");
  if (ch.resend_after_s < 1 || ch.resend_after_s > 86400)
    return invalid_config("chain.resend_after_s", "must be in [1, 86400]");
  if (ch.rpc_timeout_ms < 1 || ch.rpc_timeout_ms > 600000)
    return invalid_config("chain.rpc_timeout_ms", "must be in [1, 600000]");
  if (!ch.enabled) return ok_status();
  if (!chain::parse_http_url(ch.rpc_url))
    return invalid_config("chain.rpc_url", "must be http://HOST:PORT[/PATH] when chain.enabled");
  if (ch.keystore.empty()) return invalid_config("chain.keystore", "is required when chain.enabled (the sender's keystore)");
  if (ch.password_file.empty()) return invalid_config("chain.password_file", "is required when chain.enabled");
  if (domain.verifying_contract.is_zero())
    return invalid_config("chain.proof_registry", "anchoring needs the ProofRegistry: domain.verifying_contract is zero");
  if (!ch.proof_registry.is_zero() && ch.proof_registry != domain.verifying_contract)
    return invalid_config("chain.proof_registry", "differs from domain.verifying_contract " +
                                                      domain.verifying_contract.checksummed() +
                                                      " (the contract checks checkpoints under its own domain)");
  return ok_status();
}

// A page of quorum.page_entries entries must fit this node's server.max_body_bytes (a co-signer with the
// same config takes it): 70 bytes of JSON per 0x-hex digest ("0x" + 64 hex, quotes, comma), plus the
// envelope: the checkpoint's typed data (about 1 KiB) and a consistency proof (≤ 64 digests at any real
// size), 8 KiB in all.
constexpr std::uint64_t kPageEntryBytes = 70, kPageEnvelopeBytes = 8192;

Status check_page_fits_body(const GatewayConfig& c) {
  const std::uint64_t body = c.server.max_body_bytes;
  const std::uint64_t fits = body > kPageEnvelopeBytes ? (body - kPageEnvelopeBytes) / kPageEntryBytes : 0;
  if (c.quorum.page_entries <= fits) return ok_status();
  return invalid_config("quorum.page_entries", std::to_string(c.quorum.page_entries) +
                                                   " entries a request do not fit server.max_body_bytes (" +
                                                   std::to_string(body) + "): at most " + std::to_string(fits) +
                                                   " (about 70 bytes an entry plus 8 KiB), or a larger body limit");
}

}  // namespace

Status check_gateway_config(const GatewayConfig& c) {
  if (c.registry.domain.chain_id == 0) return invalid_config("domain.chain_id", "must be positive");
  if (!c.development && c.registry.domain.verifying_contract.is_zero()) {
    return invalid_config("domain.verifying_contract", "the zero address is allowed only in development mode");
  }
  if (auto v = registry::validate(c.registry.ledger); !v) {
    return invalid_config("ledger." + v.error().field, v.error().detail);
  }
  if (auto q = check_quality(c.quality); !q) return q;
  if (auto q = check_quorum_config(c.quorum); !q) return q;
  if (auto l = check_limits(c); !l) return l;
  if (auto ch = check_chain_config(c.chain, c.registry.domain); !ch) return ch;
  return check_page_fits_body(c);
}

}  // namespace han::gateway
