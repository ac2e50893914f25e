// hanctl log root|prove|verify and hanctl db check, run as a user would, over a real database.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "db_backend.h"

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
  std::string db = db_in(dir, "r.db");
  std::string db_arg = "'" + db + "'";  // a PostgreSQL URI holds shell characters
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
  const CliRun root = hanctl("log root --db " + db_arg + " --size 7");
  ASSERT_EQ(root.code, 0) << root.out;
  EXPECT_EQ(nlohmann::json::parse(root.out)["root"], root7);

  const CliRun inc = hanctl("log prove --db " + db_arg + " --index 3 --size 7");
  ASSERT_EQ(inc.code, 0) << inc.out;
  write("inc.json", inc.out);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("inc.json") + " --root " + root7).code, 0);
  const std::string wrong = "0x" + std::string(64, '1');
  const CliRun bad = hanctl("log verify --proof " + dir.file("inc.json") + " --root " + wrong);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("root_mismatch"), std::string::npos) << bad.out;

  const CliRun cons = hanctl("log prove --db " + db_arg + " --from 7 --to 11");
  ASSERT_EQ(cons.code, 0) << cons.out;
  write("cons.json", cons.out);
  const std::string root11 = nlohmann::json::parse(cons.out)["root2"];
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("cons.json") + " --root1 " + root7 + " --root2 " + root11).code, 0);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("cons.json") + " --root1 " + wrong + " --root2 " + root11).code, 1);
  EXPECT_NE(hanctl("log prove --db " + db_arg + " --index 11").code, 0);
}

TEST_F(CliTest, DbCheck) {
  const CliRun ok = hanctl("db check --db " + db_arg);
  EXPECT_EQ(ok.code, 0) << ok.out;
  exec_raw(db, "UPDATE log_nodes SET hash = zeroblob(32) WHERE level = 2 AND idx = 1");
  const CliRun broken = hanctl("db check --db " + db_arg);
  EXPECT_EQ(broken.code, 1);
  EXPECT_NE(broken.out.find("log_nodes level 2"), std::string::npos) << broken.out;
}

// Issue 9, defect 6: the document's own roots prove nothing; sizes and indices must be integers.
TEST_F(CliTest, VerifyNeedsATrustedRootAndIntegralFields) {
  const CliRun inc = hanctl("log prove --db " + db_arg + " --index 3 --size 7");
  ASSERT_EQ(inc.code, 0) << inc.out;
  write("inc.json", inc.out);
  const CliRun untrusted = hanctl("log verify --proof " + dir.file("inc.json"));
  EXPECT_EQ(untrusted.code, 2);
  EXPECT_NE(untrusted.out.find("no trusted root"), std::string::npos) << untrusted.out;
  EXPECT_EQ(untrusted.out.find("ok"), std::string::npos);

  nlohmann::json doc = nlohmann::json::parse(inc.out);
  for (const char* key : {"leaf_index", "tree_size"}) {
    nlohmann::json bad = doc;
    bad[key] = bad[key].get<double>() + 0.5;  // 3.5 used to be read as 3
    write("bad.json", bad.dump());
    const CliRun r = hanctl("log verify --proof " + dir.file("bad.json") + " --root " + root7);
    EXPECT_EQ(r.code, 2) << key;
    EXPECT_NE(r.out.find(std::string("invalid_proof_document at ") + key), std::string::npos) << r.out;
    bad[key] = -1;
    write("bad.json", bad.dump());
    EXPECT_EQ(hanctl("log verify --proof " + dir.file("bad.json") + " --root " + root7).code, 2) << key;
  }
  write("dup.json", inc.out.substr(0, inc.out.rfind('}')) + ",\"leaf_index\": 4}");
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("dup.json") + " --root " + root7).code, 2);

  const CliRun cons = hanctl("log prove --db " + db_arg + " --from 7 --to 11");
  write("cons.json", cons.out);
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("cons.json") + " --root1 " + root7).code, 2);
}

TEST_F(CliTest, VerifyAgainstASignedCheckpoint) {
  const RegistryConfig cfg = test_config();
  const auto oracle = key_from_seed("oracle");
  {
    auto reg = Registry::open(db, cfg, {5000, false}).value();
    auto sign = [&](const Bytes32& d) -> Result<std::vector<Signature>> { return std::vector{sign_digest(oracle, d)}; };
    const auto cp = reg->make_checkpoint(kTge + 100, sign).value();
    nlohmann::json file = {{"typedData", eip712::to_typed_data(cp.checkpoint, cfg.domain)},
                           {"signature", cp.signatures.at(0).hex()}};
    write("cp.json", file.dump());
    nlohmann::json forged = file;
    forged["typedData"]["message"]["rootHash"] = root7;  // a root the oracle never signed for size 11
    write("forged.json", forged.dump());
  }
  const CliRun inc = hanctl("log prove --db " + db_arg + " --index 9");
  ASSERT_EQ(inc.code, 0) << inc.out;
  write("inc.json", inc.out);
  const std::string signer = oracle.address().checksummed();
  const std::string base = "log verify --proof " + dir.file("inc.json") + " --db " + db_arg + " --checkpoint ";
  const CliRun good = hanctl(base + dir.file("cp.json") + " --signer " + signer);
  EXPECT_EQ(good.code, 0) << good.out;
  EXPECT_EQ(hanctl(base + dir.file("cp.json")).code, 2);  // no --signer: nothing to trust it by
  const CliRun other = hanctl(base + dir.file("cp.json") + " --signer " + key_from_seed("x").address().checksummed());
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.out.find("signer_mismatch"), std::string::npos) << other.out;
  EXPECT_EQ(hanctl(base + dir.file("forged.json") + " --signer " + signer).code, 1);
}

// Review defect: `log verify --checkpoint` trusted a checkpoint the oracle signed under any domain (the one the
// document names). The log's domain now comes from --db, --config or --chain-id + --contract, and nothing else.
TEST_F(CliTest, VerifyTrustsACheckpointOnlyUnderTheLogsDomain) {
  const RegistryConfig cfg = test_config();
  const auto oracle = key_from_seed("oracle");
  auto reg = Registry::open_read_only(db).value();
  const eip712::LogCheckpoint cp{8, reg->log_root(8).value(), kTge + 100};
  reg.reset();
  auto write_signed = [&](const std::string& name, const eip712::Domain& d) {
    write(name, nlohmann::json{{"typedData", eip712::to_typed_data(cp, d)},
                               {"signature", sign_digest(oracle, eip712::digest(cp, d)).hex()}}
                    .dump());
  };
  write_signed("cp.json", cfg.domain);
  eip712::Domain chain = cfg.domain, contract = cfg.domain, name = cfg.domain;
  chain.chain_id = 31337;
  contract.verifying_contract = Address::parse("0x000000000000000000000000000000000000dEaD").value();
  name.name = "Some Testnet Deployment";
  write_signed("chain.json", chain);
  write_signed("contract.json", contract);
  write_signed("name.json", name);
  const CliRun inc = hanctl("log prove --db " + db_arg + " --index 5 --size 8");
  ASSERT_EQ(inc.code, 0) << inc.out;
  write("inc.json", inc.out);
  write("gateway.toml", "[domain]\nchain_id = " + to_decimal(cfg.domain.chain_id) +
                            "\nverifying_contract = \"" + cfg.domain.verifying_contract.checksummed() + "\"\n");
  const std::string base = "log verify --proof " + dir.file("inc.json") + " --signer " +
                           oracle.address().checksummed() + " --checkpoint ";
  const std::string explicit_domain = " --chain-id " + to_decimal(cfg.domain.chain_id) + " --contract " +
                                      cfg.domain.verifying_contract.checksummed();
  for (const std::string& source : {" --db " + db_arg, " --config " + dir.file("gateway.toml"), explicit_domain}) {
    const CliRun good = hanctl(base + dir.file("cp.json") + source);
    EXPECT_EQ(good.code, 0) << source << good.out;
    EXPECT_EQ(good.out, "ok\n") << source;
    for (const char* other : {"chain", "contract", "name"}) {
      const CliRun r = hanctl(base + dir.file(std::string(other) + ".json") + source);
      EXPECT_EQ(r.code, 1) << other << source << r.out;
      EXPECT_NE(r.out.find("domain_mismatch"), std::string::npos) << other << source << r.out;
      EXPECT_EQ(r.out.find("ok\n"), std::string::npos) << r.out;
    }
  }
  // No way to know the log's domain, or two of them: refused before any checkpoint is read.
  for (const std::string& args : {std::string(), std::string(" --chain-id 84532"),
                                  " --contract " + cfg.domain.verifying_contract.checksummed(),
                                  " --db " + db_arg + explicit_domain}) {
    const CliRun r = hanctl(base + dir.file("cp.json") + args);
    EXPECT_EQ(r.code, 2) << args << r.out;
    EXPECT_NE(r.out.find("domain"), std::string::npos) << args << r.out;
    EXPECT_EQ(r.out.find("ok\n"), std::string::npos) << r.out;
  }
  // A root given directly needs no domain.
  EXPECT_EQ(hanctl("log verify --proof " + dir.file("inc.json") + " --root " + cp.root_hash.hex()).code, 0);
}

// Issue 9, defect 5: an --acked file with a line that does not parse fails the check.
TEST_F(CliTest, DbCheckRefusesAnUnparsableAckedLine) {
  auto reg = Registry::open_read_only(db).value();
  const std::string hash0 = reg->attestation_at(0).value()->attestation.episode_hash.hex();
  reg.reset();
  write("acked.txt", "0 " + hash0 + "\n\n");
  const CliRun ok = hanctl("db check --db " + db_arg + " --acked " + dir.file("acked.txt"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  for (const std::string& bad : {"0 " + hash0 + "\nnot-a-line\n", "0 " + hash0 + "\n1 0x1234\n",
                                "x " + hash0 + "\n", "0 " + hash0 + " extra\n", "-1 " + hash0 + "\n"}) {
    write("acked.txt", bad);
    const CliRun r = hanctl("db check --db " + db_arg + " --acked " + dir.file("acked.txt"));
    EXPECT_EQ(r.code, 2) << bad << r.out;
    EXPECT_NE(r.out.find("line "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("all checks passed"), std::string::npos) << r.out;
  }
}

// Issue 9, defect 8: a database from a newer release is refused, not checked as if it were ours.
TEST_F(CliTest, DbCheckRefusesAFutureSchema) {
  set_schema_version_raw(db, 99);
  const CliRun r = hanctl("db check --db " + db_arg);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("schema_too_new"), std::string::npos) << r.out;
  EXPECT_EQ(Registry::open_read_only(db).error().code, "schema_too_new");
}
