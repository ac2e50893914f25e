// hanctl log root|prove|verify and hanctl db check, run as a user would, over a real database.
#include <sqlite3.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "registry_fixture.h"

using namespace han;
using namespace han::registry;
using namespace han::registry::testing;

namespace {

struct CliRun {
  int code;
  std::string out;
};

CliRun hanctl(const std::string& args) {
  const std::string cmd = std::string(HAN_HANCTL) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

struct CliTest : ::testing::Test {
  TempDir dir;
  std::string db = dir.file("r.db");
  void SetUp() override {
    const RegistryConfig cfg = test_config();
    auto reg = Registry::open(db, cfg, {5000, false}).value();
    const auto oracle = key_from_seed("oracle");
    for (std::uint64_t i = 0; i < 11; ++i) {
      ASSERT_TRUE(reserve_and_accept(*reg, make_request(i, oracle, cfg.domain, oracle.address(), kTge + 5)).ok());
    }
    root7 = reg->log_root(7).value().hex();
  }
  std::string root7;
  void write(const std::string& name, const std::string& text) { std::ofstream(dir.file(name)) << text; }
};

}  // namespace

TEST_F(CliTest, RootProveVerify) {
  const CliRun root = hanctl("log root --db " + db + " --size 7");
  ASSERT_EQ(root.code, 0) << root.out;
  EXPECT_EQ(nlohmann::json::parse(root.out)["root"], root7);

  const CliRun inc = hanctl("log prove --db " + db + " --index 3 --size 7");
  ASSERT_EQ(inc.code, 0) << inc.out;
  write("inc.json", inc.out);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("inc.json") + " --root " + root7).code, 0);
  const std::string wrong = "0x" + std::string(64, '1');
  const CliRun bad = hanctl("log verify --proof " + dir.file("inc.json") + " --root " + wrong);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("root_mismatch"), std::string::npos) << bad.out;

  const CliRun cons = hanctl("log prove --db " + db + " --from 7 --to 11");
  ASSERT_EQ(cons.code, 0) << cons.out;
  write("cons.json", cons.out);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("cons.json") + " --root1 " + root7).code, 0);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("cons.json") + " --root1 " + wrong).code, 1);
  EXPECT_NE(hanctl("log prove --db " + db + " --index 11").code, 0);
}

TEST_F(CliTest, DbCheck) {
  const CliRun ok = hanctl("db check --db " + db);
  EXPECT_EQ(ok.code, 0) << ok.out;
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE log_nodes SET hash = zeroblob(32) WHERE level = 2 AND idx = 1", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const CliRun broken = hanctl("db check --db " + db);
  EXPECT_EQ(broken.code, 1);
  EXPECT_NE(broken.out.find("log_nodes level 2"), std::string::npos) << broken.out;
}
