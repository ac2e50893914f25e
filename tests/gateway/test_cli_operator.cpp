// hanctl's operator commands on mistakes a user makes (a mistyped folder, a missing option): a message that
// names the option and a non-zero exit, and nothing created.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"

namespace {

namespace fs = std::filesystem;
using han::test::CliRun;

class CliOperator : public han::test::ScratchDirTest {
 protected:
  CliRun hanctl(const std::string& args) { return han::test::run_cli(HANCTL, args, dir_); }
};

// A mistyped --data-dir made a new gateway there (keystore, registry) and printed a key the running
// gateway refuses.
TEST_F(CliOperator, ApiKeyInAFolderThatDoesNotExistIsRefused) {
  const fs::path missing = dir_ / "no-such-gateway";
  const CliRun r = hanctl("apikey create --data-dir " + missing.string() + " --role ingest");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--data-dir"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no key printed";
  EXPECT_FALSE(fs::exists(missing));
  // An existing (empty) folder is a first run: the key is made.
  fs::create_directory(dir_ / "new");
  const CliRun ok = hanctl("apikey create --data-dir " + (dir_ / "new").string() + " --role ingest");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.out.rfind("han_", 0), 0u) << ok.out;
}

// --oracles without --quorum (and no ProofRegistry to read it from) said the oracle set was missing.
TEST_F(CliOperator, AuditOraclesWithoutQuorumNamesQuorum) {
  const CliRun r = hanctl("audit --db " + (dir_ / "r.db").string() + " --oracles 0x70997970C51812dc3A010C7d01b50e0d17dc79C8");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--quorum"), std::string::npos) << r.err;
}

}  // namespace
