// Crash test: the writer child is killed with SIGKILL at random moments, 60 times; after each kill the
// database passes the integrity checker (the one behind `hanctl db check`) and every acknowledged append
// is present exactly once at its acknowledged index.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "han/registry/integrity.h"
#include "registry_fixture.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

pid_t spawn(const std::string& db, const std::string& ack) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(HAN_CRASH_CHILD, HAN_CRASH_CHILD, db.c_str(), ack.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Complete lines only: a kill can never tear a single write(), but be strict anyway.
std::vector<AckedAppend> read_acks(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  std::vector<AckedAppend> out;
  std::size_t pos = 0;
  for (std::size_t nl; (nl = all.find('\n', pos)) != std::string::npos; pos = nl + 1) {
    std::istringstream line(all.substr(pos, nl - pos));
    std::uint64_t index = 0;
    std::string hash;
    line >> index >> hash;
    out.push_back({index, Bytes32::from_hex(hash).value()});
  }
  return out;
}

}  // namespace

TEST(Crash, SigkillAtRandomMomentsLosesNoAcknowledgedAppend) {
  TempDir dir;
  const std::string db = dir.file("crash.db"), ack = dir.file("acks.txt");
  std::mt19937 rng(4242);
  constexpr int kKills = 60;
  std::size_t acked_before = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    const pid_t pid = spawn(db, ack);
    ASSERT_GT(pid, 0);
    // The first run must get the schema in place; later ones die anywhere, start-up included. Every
    // fourth run first waits for a new acknowledgement, so that the log grows however slowly the child
    // starts (under ASan on a loaded machine start-up alone outlasts the longest random delay).
    if (kill % 4 == 0) {
      for (int i = 0; i < 2000 && read_acks(ack).size() <= acked_before; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(1000, 60000)(rng)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer exited on its own (status " << status << ")";

    const auto acked = read_acks(ack);
    ASSERT_GE(acked.size(), acked_before);
    acked_before = acked.size();
    const auto report = check_integrity(db, acked);
    ASSERT_TRUE(report.ok()) << report.error().code;
    ASSERT_TRUE(report->ok()) << "after kill " << kill << ": " << report->failures.front();
    ASSERT_GE(report->log_size, acked.size());
  }
  EXPECT_GE(acked_before, static_cast<std::size_t>(kKills / 4));
}
