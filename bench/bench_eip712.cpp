// Attestation signing and recovery throughput, beside bare libsecp256k1 measured in the same run.
//
//   ./build/bench/bench_eip712 [seconds-per-measurement, default 1]
//
// Prints, per single thread: MotionAttestation digest+sign per second (fast struct path and the generic
// JSON typed-data path), signatures recovered to an address per second, and the bare libsecp256k1
// sign_recoverable / recover rates, with the ratios (library rate ÷ bare rate).
#include <secp256k1.h>
#include <secp256k1_recovery.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/secp256k1.h"
#include "han/eip712/typed_data.h"

namespace {

using Clock = std::chrono::steady_clock;

// Runs `op(i)` until `seconds` have passed (checking the clock every 64 calls); returns calls per second.
double rate(double seconds, const std::function<void(std::uint64_t)>& op) {
  for (std::uint64_t i = 0; i < 64; ++i) op(i);  // warm-up
  auto start = Clock::now();
  std::uint64_t n = 0;
  double elapsed = 0;
  do {
    for (int k = 0; k < 64; ++k) op(n++);
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return static_cast<double>(n) / elapsed;
}

han::Bytes32 digest_for(std::uint64_t i) {
  han::Bytes32 d = han::keccak256(std::string_view("bench"));
  for (int b = 0; b < 8; ++b) d.bytes[static_cast<std::size_t>(b)] ^= static_cast<std::uint8_t>(i >> (8 * b));
  return d;
}

han::eip712::MotionAttestation sample() {
  using namespace han::eip712;
  MotionAttestation a;
  a.episode_hash = han::keccak256(std::string_view("bench episode"));
  a.contributor = *han::Address::parse("0x70997970C51812dc3A010C7d01b50e0d17dc79C8");
  a.task_id = task_id("walk_forward");
  a.quality_bps = quality_bps(0.87);
  a.physics = PhysicsMetrics::from_gate(true, 9.5, 31.2, 1.4, 0.012, 0.0);
  a.band = 1;
  a.validator_id = han::keccak256(std::string_view("bench validator"));
  a.timestamp = 1700000000;
  return a;
}

volatile std::uint8_t g_sink = 0;  // keeps results observable so the optimiser cannot drop the work

void row(const char* name, double r, double bare) {
  if (bare > 0)
    std::printf("  %-44s %12.0f /s   %5.2f× bare\n", name, r, r / bare);
  else
    std::printf("  %-44s %12.0f /s\n", name, r);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
  if (seconds <= 0) {
    std::fprintf(stderr, "usage: %s [seconds-per-measurement]\n", argv[0]);
    return 2;
  }
  han::PrivateKey key = han::PrivateKey::generate();
  han::eip712::Domain domain;
  domain.verifying_contract = *han::Address::parse("0x5FbDB2315678afecb367f032d93F642f64180aa3");

  secp256k1_context* ctx = secp256k1_context_create(SECP256K1_CONTEXT_NONE);
  std::array<std::uint8_t, 32> seed{};
  han::Bytes32 s = han::keccak256(std::string_view("context seed"));
  std::copy(s.bytes.begin(), s.bytes.end(), seed.begin());
  if (!secp256k1_context_randomize(ctx, seed.data())) return 1;
  const std::uint8_t* secret = key.secret_bytes().data();

  double bare_sign = rate(seconds, [&](std::uint64_t i) {
    secp256k1_ecdsa_recoverable_signature sig;
    han::Bytes32 d = digest_for(i);
    if (!secp256k1_ecdsa_sign_recoverable(ctx, &sig, d.bytes.data(), secret, nullptr, nullptr)) std::abort();
    std::array<std::uint8_t, 64> out{};
    int recid = 0;
    secp256k1_ecdsa_recoverable_signature_serialize_compact(ctx, out.data(), &recid, &sig);
    g_sink = g_sink ^ out[0];
  });

  // 256 signatures to recover, so recovery does not see one input only.
  std::vector<std::pair<han::Bytes32, han::Signature>> signed_digests;
  for (std::uint64_t i = 0; i < 256; ++i)
    signed_digests.emplace_back(digest_for(i), han::sign_digest(key, digest_for(i)));

  double bare_recover = rate(seconds, [&](std::uint64_t i) {
    const auto& [d, sig] = signed_digests[i % signed_digests.size()];
    secp256k1_ecdsa_recoverable_signature rsig;
    secp256k1_pubkey pub;
    if (!secp256k1_ecdsa_recoverable_signature_parse_compact(ctx, &rsig, sig.bytes.data(), sig.bytes[64] - 27) ||
        !secp256k1_ecdsa_recover(ctx, &pub, &rsig, d.bytes.data()))
      std::abort();
    g_sink = g_sink ^ pub.data[0];
  });

  han::eip712::MotionAttestation a = sample();
  double attest_fast = rate(seconds, [&](std::uint64_t i) {
    a.timestamp = 1700000000 + i;
    han::Signature sig = han::sign_digest(key, han::eip712::digest(a, domain));
    g_sink = g_sink ^ sig.bytes[0];
  });
  double attest_json = rate(seconds, [&](std::uint64_t i) {
    a.timestamp = 1700000000 + i;
    auto h = han::eip712::hash_typed_data(han::eip712::to_typed_data(a, domain));
    han::Signature sig = han::sign_digest(key, h->digest);
    g_sink = g_sink ^ sig.bytes[0];
  });
  double digest_only = rate(seconds, [&](std::uint64_t i) {
    a.timestamp = 1700000000 + i;
    g_sink = g_sink ^ han::eip712::digest(a, domain).bytes[0];
  });
  double recovered = rate(seconds, [&](std::uint64_t i) {
    const auto& [d, sig] = signed_digests[i % signed_digests.size()];
    auto who = han::recover_signer(d, sig);
    g_sink = g_sink ^ who->bytes[0];
  });
  secp256k1_context_destroy(ctx);

  std::printf("bench_eip712 (one thread, %.1f s per measurement)\n", seconds);
  std::printf("bare libsecp256k1:\n");
  row("sign_recoverable + serialize", bare_sign, 0);
  row("recover (to public key)", bare_recover, 0);
  std::printf("han::eip712:\n");
  row("attestation digest (no signing)", digest_only, 0);
  row("attestation digest + sign (struct path)", attest_fast, bare_sign);
  row("attestation to JSON + hash_typed_data + sign", attest_json, bare_sign);
  row("recover_signer (checks, address)", recovered, bare_recover);
  return 0;
}
