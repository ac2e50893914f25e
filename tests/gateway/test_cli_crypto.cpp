// hanctl keygen / hash-typed / sign-typed / verify / tx-sign / demo, run as a user would (a child process).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using han::test::CliRun;

using han::test::slurp;
using han::test::spit;

class CliCrypto : public han::test::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    spit_private(dir_ / "pw", "test-password-do-not-print\n");
  }

  // Key and password files are read only at owner-only modes.
  static void spit_private(const fs::path& p, const std::string& s) {
    spit(p, s);
    fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  }

  // Runs `hanctl ARGS` through the shell, capturing stdout and stderr.
  CliRun hanctl(const std::string& args, const std::string& stdin_text = "") {
    CliRun r = han::test::run_cli(HANCTL, args, dir_, stdin_text);
    EXPECT_EQ(r.out.find("test-password-do-not-print"), std::string::npos);
    EXPECT_EQ(r.err.find("test-password-do-not-print"), std::string::npos);
    return r;
  }

  std::string path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  fs::path file(const std::string& name) const { return dir_ / name; }

  json vector(const std::string& label) {
    json all = json::parse(slurp(std::string(HAN_REFERENCE_DIR) + "/vectors/eip712_vectors.json"));
    for (const auto& v : all["vectors"])
      if (v["label"] == label) return v;
    ADD_FAILURE() << "no vector " << label;
    return {};
  }
  static json doc_of(const json& v) {
    return {
        {"types", v["types"]}, {"primaryType", v["primaryType"]}, {"domain", v["domain"]}, {"message", v["message"]}};
  }

  // The reference keystore (key of the attestation-onchain vector), copied at mode 0600.
  void install_reference_keystore() {
    json ks = json::parse(slurp(std::string(HAN_REFERENCE_DIR) + "/vectors/keystore_v3_scrypt.json"));
    spit_private(file("ref_pw"), ks["_test_password"].get<std::string>());
    spit(file("ref.json"), ks.dump());
    fs::permissions(file("ref.json"), fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  }

};

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  stat(p.c_str(), &st);
  return st.st_mode & 07777;
}

}  // namespace

TEST_F(CliCrypto, EverySubcommandHasHelp) {
  for (const char* sub : {"keygen", "hash-typed", "sign-typed", "verify", "demo", "tx-sign"}) {
    CliRun r = hanctl(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST_F(CliCrypto, HashTypedMatchesVectorFromFileAndStdin) {
  json v = vector("edge-cases");
  spit(file("doc.json"), doc_of(v).dump());
  CliRun r = hanctl("hash-typed " + path("doc.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  json out = json::parse(r.out);
  EXPECT_EQ(out["domainSeparator"], v["domainSeparator"]);
  EXPECT_EQ(out["structHash"], v["structHash"]);
  EXPECT_EQ(out["digest"], v["digest"]);
  EXPECT_EQ(json::parse(hanctl("hash-typed -", doc_of(v).dump()).out)["digest"], v["digest"]);
  CliRun batch = hanctl("hash-typed --batch",
                        doc_of(v).dump() + "\nnot json\n" + doc_of(vector("eip712-spec-mail")).dump() + "\n");
  ASSERT_EQ(batch.code, 0);
  std::istringstream lines(batch.out);
  std::string l1, l2, l3;
  std::getline(lines, l1), std::getline(lines, l2), std::getline(lines, l3);
  EXPECT_EQ(json::parse(l1)["digest"], v["digest"]);
  EXPECT_EQ(json::parse(l2)["error"]["code"], "invalid_json");
  EXPECT_EQ(json::parse(l3)["digest"], vector("eip712-spec-mail")["digest"]);
}

TEST_F(CliCrypto, HashTypedRefusesInvalidNamingField) {
  json doc = doc_of(vector("eip712-spec-mail"));
  doc["message"]["from"]["nick"] = "x";
  CliRun r = hanctl("hash-typed -", doc.dump());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown_field at message.from.nick"), std::string::npos) << r.err;
  EXPECT_NE(hanctl("hash-typed -", "{oops").code, 0);
}

TEST_F(CliCrypto, SignTypedWithReferenceKeystoreReproducesVector) {
  install_reference_keystore();
  json v = vector("attestation-onchain");
  spit(file("doc.json"), doc_of(v).dump());
  CliRun r = hanctl("sign-typed " + path("doc.json") + " --keystore " + path("ref.json") + " --password-file " +
                    path("ref_pw"));
  ASSERT_EQ(r.code, 0) << r.err;
  json out = json::parse(r.out);
  EXPECT_EQ(out["signature"], v["signature"]);
  EXPECT_EQ(out["digest"], v["digest"]);
  EXPECT_EQ(out["signer"], v["signer"]);
}

TEST_F(CliCrypto, KeygenSignVerifyRoundTrip) {
  CliRun gen = hanctl("keygen --out " + path("k.json") + " --scrypt-n 1024 --password-file " + path("pw"));
  ASSERT_EQ(gen.code, 0) << gen.err;
  ASSERT_EQ(gen.out.size(), 43u) << gen.out;  // "0x" + 40 hex + newline: the address and nothing else
  std::string address = gen.out.substr(0, 42);
  EXPECT_EQ(mode_of(file("k.json")), 0600u);
  EXPECT_EQ(json::parse(slurp(file("k.json")))["crypto"]["kdfparams"]["n"], 1024);
  EXPECT_NE(gen.err.find("scrypt N = 1024 is below 131072"), std::string::npos) << gen.err;  // a weak KDF is said
  EXPECT_NE(hanctl("keygen --out " + path("k.json") + " --scrypt-n 1024 --password-file " + path("pw")).code, 0)
      << "must refuse to overwrite a key";
  EXPECT_NE(hanctl("keygen --out " + path("k2.json") + " --scrypt-n 1000 --password-file " + path("pw")).code, 0);

  spit(file("doc.json"), doc_of(vector("eip712-spec-mail")).dump());
  CliRun sign =
      hanctl("sign-typed " + path("doc.json") + " --keystore " + path("k.json") + " --password-file " + path("pw"));
  ASSERT_EQ(sign.code, 0) << sign.err;
  json s = json::parse(sign.out);
  EXPECT_EQ(s["signer"], address);

  CliRun ok = hanctl("verify " + path("doc.json") + " --signature " + s["signature"].get<std::string>() +
                     " --expect-signer " + address);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(json::parse(ok.out), (json{{"valid", true}, {"signer", address}}));

  CliRun wrong = hanctl("verify " + path("doc.json") + " --signature " + s["signature"].get<std::string>() +
                        " --expect-signer 0x0000000000000000000000000000000000000001");
  EXPECT_EQ(wrong.code, 1);
  EXPECT_EQ(json::parse(wrong.out)["valid"], false);
  EXPECT_NE(json::parse(wrong.out)["reason"].get<std::string>().find("signer_mismatch"), std::string::npos);

  // An attestation file {typedData, signature} verifies without --signature.
  spit(file("att.json"), json{{"typedData", doc_of(vector("eip712-spec-mail"))}, {"signature", s["signature"]}}.dump());
  CliRun unchecked = hanctl("verify " + path("att.json"));
  EXPECT_EQ(unchecked.code, 0);
  EXPECT_EQ(json::parse(unchecked.out), (json{{"valid", true}, {"signer", address}, {"signerChecked", false}}));
  EXPECT_NE(unchecked.err.find("signer was not checked"), std::string::npos) << unchecked.err;
  EXPECT_EQ(ok.err.find("not checked"), std::string::npos) << ok.err;
}

TEST_F(CliCrypto, VerifyRefusesHighSAndBadV) {
  json v = vector("eip712-spec-mail");
  spit(file("doc.json"), doc_of(v).dump());
  for (const char* which : {"high_s_signature", "v01_signature"}) {
    CliRun r = hanctl("verify " + path("doc.json") + " --signature " + v["negative"][which].get<std::string>());
    EXPECT_EQ(r.code, 1) << which;
    json out = json::parse(r.out);
    EXPECT_EQ(out["valid"], false);
    EXPECT_NE(out["reason"].get<std::string>().find("invalid_signature"), std::string::npos);
  }
  EXPECT_EQ(hanctl("verify " + path("doc.json") + " --signature " + v["signature"].get<std::string>()).code, 0);
}

TEST_F(CliCrypto, KeystoreModeAndPasswordEnforced) {
  ASSERT_EQ(hanctl("keygen --out " + path("k.json") + " --scrypt-n 1024 --password-file " + path("pw")).code, 0);
  spit(file("doc.json"), doc_of(vector("eip712-spec-mail")).dump());
  spit_private(file("bad_pw"), "not-the-password");
  CliRun bad =
      hanctl("sign-typed " + path("doc.json") + " --keystore " + path("k.json") + " --password-file " + path("bad_pw"));
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("wrong_password"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("not-the-password"), std::string::npos);
  fs::permissions(file("k.json"), fs::perms::group_read, fs::perm_options::add);
  CliRun loose =
      hanctl("sign-typed " + path("doc.json") + " --keystore " + path("k.json") + " --password-file " + path("pw"));
  EXPECT_NE(loose.code, 0);
  EXPECT_NE(loose.err.find("0600"), std::string::npos) << loose.err;
}

TEST_F(CliCrypto, TxSignMatchesEthersVector) {
  install_reference_keystore();
  json tx = json::parse(R"({"chainId":84532,"nonce":7,"maxPriorityFeePerGas":"1500000000","maxFeePerGas":"0x6fc23ac00",
    "gasLimit":100000,"to":"0x5FbDB2315678afecb367f032d93F642f64180aa3","value":"12345678901234567890",
    "data":"0xa9059cbb0000000000000000000000002c7536e3605d9c16a7a3d7b1898e529396a65c230000000000000000000000000000000000000000000000000000000000000001",
    "accessList":[{"address":"0x70997970C51812dc3A010C7d01b50e0d17dc79C8",
                   "storageKeys":["0x0000000000000000000000000000000000000000000000000000000000000001"]}]})");
  CliRun r = hanctl("tx-sign - --keystore " + path("ref.json") + " --password-file " + path("ref_pw"), tx.dump());
  ASSERT_EQ(r.code, 0) << r.err;
  json out = json::parse(r.out);
  EXPECT_EQ(out["hash"], "0x755f4d3f57daaec064d0f33231b1894b9e62f3fff77a64480a8934922b895fea");  // ethers 6.17.0
  EXPECT_EQ(out["from"], "0x2c7536E3605D9C16a7a3D7b1898e529396a65c23");
}

TEST_F(CliCrypto, DemoGoesThroughThePipelineAndVerifies) {
  fs::path data = dir_ / "var";
  CliRun first = hanctl("demo --data-dir '" + data.string() + "'");
  ASSERT_EQ(first.code, 0) << first.err;
  json out = json::parse(first.out);
  EXPECT_EQ(out["verified"], true);
  EXPECT_EQ(out["status"], 201);
  EXPECT_NE(out["note"].get<std::string>().find("SAMPLE"), std::string::npos);
  EXPECT_EQ(out["typedData"]["primaryType"], "MotionAttestation");
  // The attestation carries what the embedded gate measured on the bundled motion, not made-up numbers.
  const json& message = out["typedData"]["message"];
  CliRun hash = hanctl("hash-motion " + std::string(HAN_SOURCE_DIR) + "/robots/unitree_g1/samples/walk_0.5.csv");
  ASSERT_EQ(hash.code, 0) << hash.err;
  EXPECT_EQ(message["episodeHash"].get<std::string>() + "\n", hash.out);
  EXPECT_EQ(message["physics"]["survived"], true);
  EXPECT_EQ(message["band"], out["band"]);
  EXPECT_GE(message["band"].get<int>(), 3);
  EXPECT_EQ(message["physics"]["trackedMs"], 10000);
  EXPECT_EQ(out["logIndex"], 0);
  const fs::path state = data / "han-gateway";
  EXPECT_EQ(mode_of(state / "oracle.keystore.json"), 0600u);
  EXPECT_EQ(mode_of(state / "oracle.password"), 0600u);
  std::string password = slurp(state / "oracle.password");
  password.pop_back();
  EXPECT_EQ(first.out.find(password), std::string::npos);
  EXPECT_EQ(first.err.find(password), std::string::npos);

  // The printed typed data and signature verify independently.
  spit(file("att.json"), out.dump());
  CliRun check = hanctl("verify " + path("att.json") + " --expect-signer " + out["signer"].get<std::string>());
  EXPECT_EQ(check.code, 0) << check.out;

  // Again: the same episode, the same key, the stored attestation (200), nothing new in the log.
  CliRun second = hanctl("demo --data-dir '" + data.string() + "'");
  ASSERT_EQ(second.code, 0) << second.err;
  const json again = json::parse(second.out);
  EXPECT_EQ(again["signer"], out["signer"]);
  EXPECT_EQ(again["status"], 200);
  EXPECT_EQ(again["digest"], out["digest"]);

  fs::permissions(state / "oracle.keystore.json", fs::perms::others_read, fs::perm_options::add);
  CliRun loose = hanctl("demo --data-dir '" + data.string() + "'");
  EXPECT_NE(loose.code, 0);
  EXPECT_NE(loose.err.find("0600"), std::string::npos);
}

TEST_F(CliCrypto, DemoNeverChangesTheDataDirsMode) {
  fs::path shared = dir_ / "shared";
  fs::create_directory(shared);
  fs::permissions(shared, fs::perms::all | fs::perms::sticky_bit, fs::perm_options::replace);  // like /tmp
  CliRun r = hanctl("demo --data-dir '" + shared.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(mode_of(shared), 01777u);
  EXPECT_EQ(mode_of(shared / "han-gateway"), 0700u);
}
