// Shared test helpers for the registry tests: a temporary folder, a ledger config, signed requests, and an
// independent in-memory RFC 6962 implementation (straight from the RFC's recursive definitions).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/secp256k1.h"
#include "han/registry/registry.h"

namespace han::registry::testing {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "han_registry_XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline constexpr std::uint64_t kTge = 1'700'000'000;  // 2023-11-14T22:13:20Z

inline RegistryConfig test_config() {
  RegistryConfig c;
  c.domain.verifying_contract = Address::parse("0x00000000000000000000000000000000000000aa").value();
  c.ledger.tge_time = kTge;
  c.ledger.epoch_length_s = 604800;
  c.ledger.base_capacity = 3;
  c.ledger.credit_price_wei = uint256("1000000000000000000");  // 1 HAN per credit
  c.ledger.routing_bps = {2000, 1000, 3000, 1500, 1000, 1000, 500};
  return c;
}

inline PrivateKey key_from_seed(std::string_view seed) { return PrivateKey::from_bytes(keccak256(seed).view()).value(); }

/// A complete accepted-episode request for episode number `i`, signed by `oracle`.
inline AcceptRequest make_request(std::uint64_t i, const PrivateKey& oracle, const eip712::Domain& domain,
                                  const Address& contributor, std::uint64_t timestamp) {
  AcceptRequest r;
  auto& a = r.attestation;
  a.episode_hash = keccak256("episode-" + std::to_string(i));
  a.contributor = contributor;
  a.task_id = eip712::task_id("fold-clothes");
  a.quality_bps = 8125;
  a.physics = eip712::PhysicsMetrics{true, 4000, 31500, 12000, 120, 40};
  a.band = 4;
  a.validator_id = keccak256(std::string_view("validator"));
  a.timestamp = timestamp;
  r.signatures = {sign_digest(oracle, eip712::digest(a, domain))};
  r.meta.source = "lab_a";
  r.meta.task = "fold-clothes";
  r.meta.embodiment = "human";
  r.meta.robot_name = "unitree_g1";
  r.meta.num_frames = 120;
  r.meta.submission_sig = Bytes(65, 0x11);
  r.meta.device = Address::parse("0x00000000000000000000000000000000000000dd").value();
  r.meta.captured_at = timestamp - 60;
  r.metrics = {true, 4.0, 31.5, 1.2, 0.012, 0.004};
  r.quality = 0.8125;
  r.novelty = 0.5;
  r.weight = {1.0, 1.0, 0.75};
  return r;
}

/// accept_episode after reserving the request's digest in the signing record, as the gateway does.
inline Result<AcceptOutcome> reserve_and_accept(Registry& reg, const AcceptRequest& r) {
  const auto& a = r.attestation;
  auto reserved = reg.reserve_signing(SigningKind::attestation, a.episode_hash.view(),
                                      eip712::digest(a, reg.config().domain), a.timestamp);
  if (!reserved) return reserved.error();
  return reg.accept_episode(r);
}

// ---- Independent RFC 6962 §2.1 reference (recursive MTH / PATH / PROOF over leaf data) ----
namespace rfc {

inline Bytes32 h(const Bytes& b) { return sha256(b); }
inline Bytes32 leaf(const Bytes& d) {
  Bytes b{0x00};
  b.insert(b.end(), d.begin(), d.end());
  return h(b);
}
inline Bytes32 node(const Bytes32& l, const Bytes32& r) {
  Bytes b{0x01};
  b.insert(b.end(), l.bytes.begin(), l.bytes.end());
  b.insert(b.end(), r.bytes.begin(), r.bytes.end());
  return h(b);
}
inline std::size_t k_of(std::size_t n) {
  std::size_t k = 1;
  while (k * 2 < n) k *= 2;
  return k;
}
// MTH over leaf hashes lh[b, e).
inline Bytes32 mth(const std::vector<Bytes32>& lh, std::size_t b, std::size_t e) {
  if (e - b == 1) return lh[b];
  const std::size_t k = k_of(e - b);
  return node(mth(lh, b, b + k), mth(lh, b + k, e));
}
inline void path(const std::vector<Bytes32>& lh, std::size_t m, std::size_t b, std::size_t e, std::vector<Bytes32>& out) {
  if (e - b <= 1) return;
  const std::size_t k = k_of(e - b);
  if (m < k) {
    path(lh, m, b, b + k, out);
    out.push_back(mth(lh, b + k, e));
  } else {
    path(lh, m - k, b + k, e, out);
    out.push_back(mth(lh, b, b + k));
  }
}
inline void subproof(const std::vector<Bytes32>& lh, std::size_t m, std::size_t b, std::size_t e, bool whole,
                     std::vector<Bytes32>& out) {
  const std::size_t n = e - b;
  if (m == n) {
    if (!whole) out.push_back(mth(lh, b, e));
    return;
  }
  const std::size_t k = k_of(n);
  if (m <= k) {
    subproof(lh, m, b, b + k, whole, out);
    out.push_back(mth(lh, b + k, e));
  } else {
    subproof(lh, m - k, b + k, e, false, out);
    out.push_back(mth(lh, b, b + k));
  }
}

}  // namespace rfc
}  // namespace han::registry::testing
