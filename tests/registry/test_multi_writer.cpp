// Several writer processes on one database at once (the gateway instances of a scaled-out service), one
// of them killed with SIGKILL mid-run: every acknowledged append is in the log exactly once at its
// acknowledged index, episodes submitted by all writers at once got exactly one leaf, the log has one
// order without gaps (the integrity checker recomputes it), and every checkpoint matches its tree size.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "db_backend.h"
#include "han/registry/integrity.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

pid_t spawn(const std::string& db, const std::string& ack, int lane) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string l = std::to_string(lane);
    ::execl(HAN_CRASH_CHILD, HAN_CRASH_CHILD, db.c_str(), ack.c_str(), l.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

std::vector<AckedAppend> read_acks(const std::string& path) {
  std::ifstream in(path);
  std::vector<AckedAppend> out;
  std::uint64_t index = 0;
  std::string hash;
  while (in >> index >> hash) out.push_back({index, Bytes32::from_hex(hash).value()});
  return out;
}

// Waits (bounded) until the writer acknowledged `n` appends; false if it never did.
bool wait_for_acks(const std::string& path, std::size_t n) {
  for (int i = 0; i < 6000; ++i) {
    if (read_acks(path).size() >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

void kill_and_reap(pid_t pid) {
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "a writer exited on its own (status " << status << ")";
}

// Kills and reaps the writers still running when the test ends early (a failed ASSERT returns at once):
// a writer left alive keeps CTest's output pipe open, and CTest waits for it until the test's timeout.
struct Writers {
  std::vector<pid_t> pids;
  ~Writers() {
    for (pid_t pid : pids) {
      if (pid > 0 && ::kill(pid, SIGKILL) == 0) ::waitpid(pid, nullptr, 0);
    }
  }
};

}  // namespace

TEST(MultiWriter, ConcurrentProcessesKeepOneLogAndLoseNothingAcknowledged) {
  TempDir dir;
  const std::string db = db_in(dir, "shared.db");
  constexpr int kWriters = 3;
  { ASSERT_TRUE(Registry::open(db, test_config()).ok()); }  // schema in place before they race
  Writers writers;
  std::vector<pid_t>& pids = writers.pids;
  std::vector<std::string> acks;
  for (int w = 0; w < kWriters; ++w) {
    acks.push_back(dir.file("acks" + std::to_string(w) + ".txt"));
    pids.push_back(spawn(db, acks.back(), w + 1));
  }
  // Writer 0 dies mid-run; a replacement in its lane starts on the same database.
  ASSERT_TRUE(wait_for_acks(acks[0], 15));
  kill_and_reap(std::exchange(pids[0], -1));
  pids[0] = spawn(db, acks[0], 1);
  for (const auto& a : acks) ASSERT_TRUE(wait_for_acks(a, 30)) << a;
  for (pid_t& pid : pids) kill_and_reap(std::exchange(pid, -1));

  std::vector<AckedAppend> all;
  std::map<std::uint64_t, Bytes32> by_index;
  for (const auto& a : acks) {
    for (const auto& ack : read_acks(a)) {
      auto [it, fresh] = by_index.emplace(ack.log_index, ack.episode_hash);
      EXPECT_TRUE(fresh) << "log index " << ack.log_index << " acknowledged twice";
      all.push_back(ack);
    }
  }
  const auto report = check_integrity(db, all);
  ASSERT_TRUE(report.ok()) << report.error().code;
  ASSERT_TRUE(report->ok()) << report->failures.front();
  EXPECT_GE(report->log_size, all.size());

  // Shared episodes: one leaf each however many writers submitted them.
  auto reg = Registry::open_read_only(db).value();
  std::map<Bytes32, int> leaves_per_episode;
  for (std::uint64_t i = 0; i < report->log_size; ++i) {
    ++leaves_per_episode[reg->attestation_at(i).value().value().attestation.episode_hash];
  }
  for (const auto& [hash, n] : leaves_per_episode) EXPECT_EQ(n, 1) << hash.hex();
  EXPECT_EQ(leaves_per_episode.size(), report->log_size);
  const std::vector<StoredCheckpoint> checkpoints = reg->checkpoints().value();
  EXPECT_FALSE(checkpoints.empty());
  for (const auto& cp : checkpoints) {
    EXPECT_EQ(cp.checkpoint.root_hash, reg->log_root(cp.checkpoint.tree_size).value()) << cp.checkpoint.tree_size;
  }
}
