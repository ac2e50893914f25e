// Issue 9, defect 8: the auditor reads a cleanly closed WAL database where it cannot write (a read-only
// folder: no -wal or -shm can be created), and refuses a database from a newer schema.
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "han/registry/integrity.h"
#include "registry_fixture.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;
namespace fs = std::filesystem;

namespace {

constexpr uid_t kNobody = 65534;

// Runs `body` in a child that cannot write `dir` (as nobody when we are root, who writes anywhere);
// returns the child's exit status.
template <typename F>
int in_child_without_write_access(F body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)) ::_exit(100);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct ReadOnlyPlace : ::testing::Test {
  TempDir dir;
  fs::path folder = dir.path / "ro";
  std::string db = (folder / "r.db").string();

  void SetUp() override {
    fs::create_directories(folder);
    const RegistryConfig cfg = test_config();
    auto reg = Registry::open(db, cfg, {5000, false}).value();
    const auto oracle = key_from_seed("oracle");
    for (std::uint64_t i = 0; i < 5; ++i)
      ASSERT_TRUE(reserve_and_accept(*reg, make_request(i, oracle, cfg.domain, oracle.address(), kTge + 5)).ok());
    reg.reset();  // the last connection closes: -wal and -shm are removed
    ASSERT_FALSE(fs::exists(db + "-wal"));
    ::chmod(dir.path.c_str(), 0755);
    ::chmod(db.c_str(), 0644);
    ::chmod(folder.c_str(), 0555);
  }
  void TearDown() override { ::chmod(folder.c_str(), 0755); }
};

TEST_F(ReadOnlyPlace, OpenReadOnlyAndIntegrityCheckWork) {
  const int rc = in_child_without_write_access([&] {
    auto reg = Registry::open_read_only(db);
    if (!reg) return 1;
    auto size = (*reg)->log_size();
    if (!size || *size != 5) return 2;
    reg->reset();
    auto report = check_integrity(db, {});
    if (!report || !report->ok() || report->log_size != 5) return 3;
    return 0;
  });
  EXPECT_EQ(rc, 0);
  EXPECT_FALSE(fs::exists(db + "-shm"));
  EXPECT_FALSE(fs::exists(db + "-wal"));
}

TEST_F(ReadOnlyPlace, FutureSchemaIsRefused) {
  ::chmod(folder.c_str(), 0755);
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version = 99", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  auto reg = Registry::open_read_only(db);
  ASSERT_FALSE(reg.ok());
  EXPECT_EQ(reg.error().code, "schema_too_new");
  auto report = check_integrity(db, {});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().code, "schema_too_new");
}

}  // namespace
