// Registry throughput: accepted-episode appends per second (durable, then bulk) and inclusion /
// consistency proof times at N leaves (default 1 000 000).
//
//   bench_registry [N] [--db PATH|postgresql://URI] [--keep] [--writers W]
//
// --writers W then measures durable appends from 1, 2, …, W concurrent writers (threads, each with its own
// connection, as W gateway instances would be; 600 appends per step), all on the one log.
//
// The bulk phase opens the database with synchronous=OFF (PostgreSQL: synchronous_commit=off; the
// durable phase shows the fsync cost); a PostgreSQL database must start empty (a fresh createdb);
// one oracle signature is reused because signing speed is measured by the eip712 benchmarks, not here.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench_args.h"
#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/registry/merkle.h"
#include "han/registry/registry.h"

using namespace han;
using namespace han::registry;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

AcceptRequest request(std::uint64_t i, const Signature& sig, const Address& contributor) {
  AcceptRequest r;
  auto& a = r.attestation;
  a.episode_hash = keccak256("bench-episode-" + std::to_string(i));
  a.contributor = contributor;
  a.task_id = eip712::task_id("fold-clothes");
  a.quality_bps = 8000;
  a.physics = {true, 4000, 30000, 10000, 100, 20};
  a.band = 4;
  a.timestamp = 1'700'000'000 + i;
  r.signatures = {sig};
  r.meta.task = "fold-clothes";
  r.quality = 0.8;
  return r;
}

RegistryConfig config() {
  RegistryConfig c;
  c.domain.verifying_contract = Address::parse("0x00000000000000000000000000000000000000aa").value();
  c.ledger.tge_time = 1'700'000'000;
  c.ledger.base_capacity = 1'000'000'000;
  return c;
}

bool append_range(Registry& reg, std::uint64_t begin, std::uint64_t end, const Signature& sig, const Address& who) {
  for (std::uint64_t i = begin; i < end; ++i) {
    const AcceptRequest r = request(i, sig, who);
    const auto& a = r.attestation;
    auto reserved = reg.reserve_signing(SigningKind::attestation, a.episode_hash.view(),
                                        eip712::digest(a, reg.config().domain), a.timestamp);
    auto out = reserved ? reg.accept_episode(r) : Result<AcceptOutcome>(reserved.error());
    if (!out) {
      std::fprintf(stderr, "accept %llu failed: %s %s\n", static_cast<unsigned long long>(i), out.error().code.c_str(),
                   out.error().detail.c_str());
      return false;
    }
  }
  return true;
}

// `writers` threads, each its own durable Registry on `path`, append [begin, begin + count) between them.
bool concurrent_appends(const std::string& path, unsigned writers, std::uint64_t begin, std::uint64_t count,
                        const Signature& sig, const Address& who) {
  std::vector<std::unique_ptr<Registry>> regs;
  for (unsigned w = 0; w < writers; ++w) {
    auto r = Registry::open(path, config(), {5000, true});
    if (!r) return false;
    regs.push_back(std::move(*r));
  }
  std::vector<char> ok(writers, 0);
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < writers; ++w) {
    threads.emplace_back([&, w] {
      ok[w] = append_range(*regs[w], begin + count * w / writers, begin + count * (w + 1) / writers, sig, who);
    });
  }
  for (auto& t : threads) t.join();
  const double s = seconds_since(t0);
  std::printf("durable appends, %u concurrent writer(s): %llu in %.2f s = %.0f appends/s\n", writers,
              static_cast<unsigned long long>(count), s, count / s);
  for (char c : ok) {
    if (!c) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they happen
  std::uint64_t n = 1'000'000;
  std::string path = (std::filesystem::temp_directory_path() / "han_bench_registry.db").string();
  bool keep = false;
  unsigned max_writers = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--db" && i + 1 < argc) {
      path = argv[++i];
    } else if (a == "--keep") {
      keep = true;
    } else if (a == "--writers" && i + 1 < argc) {
      max_writers = static_cast<unsigned>(han::bench::count_arg("bench_registry", "--writers", argv[++i], 1, 64));
    } else {
      n = han::bench::count_arg("bench_registry", "the append count", a, 1, 1ull << 40);
    }
  }
  const bool postgres = path.starts_with("postgresql://") || path.starts_with("postgres://");
  if (!postgres) {
    for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(path + ext);
  }
  const auto oracle = PrivateKey::from_bytes(keccak256(std::string_view("bench oracle")).view()).value();
  const Signature sig = sign_digest(oracle, keccak256(std::string_view("any")));
  const Address who = oracle.address();

  const std::uint64_t durable_n = std::min<std::uint64_t>(500, n);
  {
    auto opened = Registry::open(path, config(), {5000, true});
    if (!opened) {
      std::fprintf(stderr, "bench_registry: %s: %s\n", opened.error().code.c_str(), opened.error().detail.c_str());
      return 1;
    }
    auto& reg = *opened;
    if (reg->log_size().value() != 0) {
      std::fprintf(stderr, "bench_registry: the database is not empty (use a fresh one)\n");
      return 1;
    }
    const auto t0 = Clock::now();
    if (!append_range(*reg, 0, durable_n, sig, who)) return 1;
    const double s = seconds_since(t0);
    std::printf("durable appends (synchronous=FULL): %llu in %.2f s = %.0f appends/s\n",
                static_cast<unsigned long long>(durable_n), s, durable_n / s);
  }
  auto reg = Registry::open(path, config(), {5000, false}).value();
  const auto t0 = Clock::now();
  for (std::uint64_t done = durable_n; done < n;) {
    const std::uint64_t next = std::min(n, done + 100'000);
    if (!append_range(*reg, done, next, sig, who)) return 1;
    done = next;
    std::fprintf(stderr, "  %llu / %llu leaves\n", static_cast<unsigned long long>(done), static_cast<unsigned long long>(n));
  }
  const double bulk = seconds_since(t0);
  if (n > durable_n) {
    std::printf("bulk appends (synchronous=OFF): %llu in %.1f s = %.0f appends/s\n",
                static_cast<unsigned long long>(n - durable_n), bulk, (n - durable_n) / bulk);
  }

  std::mt19937_64 rng(1);
  constexpr int kProofs = 2000;
  const Bytes32 root = reg->log_root().value();
  auto t1 = Clock::now();
  for (int i = 0; i < kProofs; ++i) {
    const auto p = reg->inclusion_proof(rng() % n).value();
    if (!merkle::verify_inclusion(p.index, p.tree_size, p.leaf_hash.view(), merkle::to_bytes(p.proof), root.view())) return 1;
  }
  std::printf("inclusion proof at %llu leaves (build + verify): %.1f us each\n", static_cast<unsigned long long>(n),
              seconds_since(t1) / kProofs * 1e6);
  t1 = Clock::now();
  for (int i = 0; i < kProofs; ++i) (void)reg->consistency_proof(1 + rng() % n, n).value();
  std::printf("consistency proof to %llu leaves: %.1f us each\n", static_cast<unsigned long long>(n),
              seconds_since(t1) / kProofs * 1e6);
  t1 = Clock::now();
  for (int i = 0; i < kProofs; ++i) (void)reg->log_root(1 + rng() % n).value();
  std::printf("root at a random past size: %.1f us each\n", seconds_since(t1) / kProofs * 1e6);
  reg.reset();
  constexpr std::uint64_t kWriterAppends = 600;
  for (unsigned w = 1; w <= max_writers; ++w) {
    if (!concurrent_appends(path, w, n + (w - 1) * kWriterAppends, kWriterAppends, sig, who)) return 1;
  }
  if (!keep && !postgres) {
    for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(path + ext);
  }
  return 0;
}
