// hanctl hash-typed / sign-typed / verify on hostile input (issue 9, defects 4, 11, 13): every --batch line
// gets its own answer, and no error quotes the input it could not parse.
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"

using nlohmann::json;

namespace {

using han::test::CliRun;

class CliHostileJson : public han::test::ScratchDirTest {
 protected:
  CliRun hanctl(const std::string& args, const std::string& stdin_text = "") {
    return han::test::run_cli(HANCTL, args, dir_, stdin_text);
  }
  std::string path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }

  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
};

const char* kDoc =
    R"({"types":{"T":[{"name":"x","type":"uint256"}]},"primaryType":"T","domain":{"name":"D"},"message":{"x":1}})";

TEST_F(CliHostileJson, BatchAnswersEveryLineEvenAfterAnOutOfRangeNumber) {
  const std::string input = std::string(kDoc) + "\n[1e999]\n" +
                            R"({"types":{},"primaryType":"T","domain":{},"message":{"x":1e999}})" + "\n" +
                            R"({"a":1,"a":2})" + "\n" + kDoc + "\n";
  for (const char* cmd : {"hash-typed --batch", "verify --batch"}) {
    CliRun r = hanctl(cmd, input);
    ASSERT_EQ(r.code, 0) << cmd << r.err;
    auto out = lines(r.out);
    ASSERT_EQ(out.size(), 5u) << cmd << r.out;
    for (int i : {1, 2, 3})
      EXPECT_EQ(json::parse(out[i])["error"]["code"], i == 3 ? "json_duplicate_key" : "invalid_json") << out[i];
    // The lines after the bad ones are still answered: a digest, or a verdict on the missing signature.
    EXPECT_TRUE(json::parse(out[4]).contains(std::string(cmd).starts_with("verify") ? "valid" : "digest")) << out[4];
  }
}

TEST_F(CliHostileJson, ParseErrorsDoNotEchoTheFile) {
  han::test::spit(dir_ / "password.txt", "correct-horse-battery-staple\n");
  for (const char* cmd : {"hash-typed", "verify --signature 0x00"}) {
    CliRun r = hanctl(std::string(cmd) + " " + path("password.txt"));
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find("invalid JSON"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("corr"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("corr"), std::string::npos) << r.out;
  }
  CliRun r = hanctl("hash-typed -", "[1e999, \"correct-horse\"]");
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.err.find("1e999"), std::string::npos) << r.err;
}

TEST_F(CliHostileJson, DuplicateKeysInAFileAreRefused) {
  han::test::spit(dir_ / "dup.json",
                  R"({"types":{"T":[{"name":"x","type":"uint256"}]},"primaryType":"T","domain":{"name":"D"},)"
                  R"("message":{"x":1,"x":2}})");
  CliRun r = hanctl("hash-typed " + path("dup.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("json_duplicate_key at message.x"), std::string::npos) << r.err;
}

}  // namespace
