// Several threads append (accept) while others read roots and proofs: every proof a reader gets verifies
// against the root it read at that size, all appends land exactly once, and the checker passes.

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "han/registry/integrity.h"
#include "han/registry/merkle.h"
#include "db_backend.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

TEST(Concurrency, WritersAndReadersAgree) {
  TempDir dir;
  const RegistryConfig cfg = test_config();
  auto reg = Registry::open(db_in(dir, "r.db"), cfg, {5000, false}).value();
  constexpr int kWriters = 3, kPerWriter = 40, kReaders = 3;
  std::atomic<int> failures{0}, proofs{0};
  std::atomic<bool> done{false};
  std::vector<std::thread> threads;
  for (int w = 0; w < kWriters; ++w) {
    threads.emplace_back([&, w] {
      const auto oracle = key_from_seed("oracle");
      const Address own = key_from_seed("c" + std::to_string(w)).address();
      const Address shared = key_from_seed("shared").address();
      for (int i = 0; i < kPerWriter; ++i) {
        // Writers share half their episodes (the same attestation, so the same reserved digest): the
        // duplicate must be recorded once.
        const std::uint64_t n = static_cast<std::uint64_t>(i % 2 == 0 ? i : w * 1000 + i);
        const Address& contributor = i % 2 == 0 ? shared : own;
        auto out = reserve_and_accept(*reg, make_request(n, oracle, cfg.domain, contributor, kTge + 100));
        if (!out) ++failures;
      }
    });
  }
  for (int r = 0; r < kReaders; ++r) {
    threads.emplace_back([&] {
      while (!done) {
        auto size = reg->log_size();
        if (!size) {
          ++failures;
          continue;
        }
        if (*size == 0) continue;
        auto root = reg->log_root(*size);
        auto p = reg->inclusion_proof(*size / 2, *size);
        if (!root || !p ||
            !merkle::verify_inclusion(p->index, p->tree_size, p->leaf_hash.view(), merkle::to_bytes(p->proof), root->view())) {
          ++failures;
        }
        ++proofs;
      }
    });
  }
  for (int w = 0; w < kWriters; ++w) threads[static_cast<std::size_t>(w)].join();
  done = true;
  for (std::size_t i = kWriters; i < threads.size(); ++i) threads[i].join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_GT(proofs.load(), 0);
  // 20 shared even episodes + 3 × 20 distinct odd ones.
  EXPECT_EQ(reg->log_size().value(), 20u + 3u * 20u);
  reg.reset();
  const auto report = check_integrity(db_in(dir, "r.db")).value();
  EXPECT_TRUE(report.ok()) << report.failures.front();
}

// A second process-like writer (another connection) holding the write lock makes us wait a bounded time,
// then fail with db_busy: never a silent drop.
TEST(Concurrency, BusyBeyondTheBoundIsAnError) {
  TempDir dir;
  const RegistryConfig cfg = test_config();
  auto a = Registry::open(db_in(dir, "r.db"), cfg, {50, false}).value();
  auto other = std::make_unique<ForeignWriter>(db_in(dir, "r.db"));
  const auto out = reserve_and_accept(*a, make_request(1, key_from_seed("o"), cfg.domain, key_from_seed("c").address(), kTge));
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().code, "db_busy");
  other.reset();
  EXPECT_TRUE(reserve_and_accept(*a, make_request(1, key_from_seed("o"), cfg.domain, key_from_seed("c").address(), kTge)).ok());
}

// The writer lock is per registry: a writer holding another registry's lock (another SQLite file; on
// PostgreSQL another schema of the same database) never makes this one wait.
TEST(Concurrency, AnotherRegistrysWriterDoesNotBlock) {
  TempDir dir;
  const RegistryConfig cfg = test_config();
  auto a = Registry::open(db_in(dir, "a.db"), cfg, {50, false}).value();
  (void)Registry::open(db_in(dir, "b.db"), cfg, {50, false}).value();  // b exists (its schema, its tables)
  ForeignWriter other(db_in(dir, "b.db"));
  EXPECT_TRUE(reserve_and_accept(*a, make_request(1, key_from_seed("o"), cfg.domain, key_from_seed("c").address(), kTge)).ok());
}
