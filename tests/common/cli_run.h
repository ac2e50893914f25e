// Running hanctl as a user would (a child process through the shell), for the CLI tests of every library.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace han::test {

struct CliRun {
  int code = -1;  ///< exit status, -1 when the child did not exit normally
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

/// Runs `'program' args` with `stdin_text` on standard input; stdout and stderr are captured through files
/// in `scratch` (which must exist).
inline CliRun run_cli(const std::string& program, const std::string& args, const std::filesystem::path& scratch,
                      const std::string& stdin_text = "") {
  spit(scratch / "stdin", stdin_text);
  const std::string cmd = "'" + program + "' " + args + " <'" + (scratch / "stdin").string() + "' >'" +
                          (scratch / "stdout").string() + "' 2>'" + (scratch / "stderr").string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(scratch / "stdout"), slurp(scratch / "stderr")};
}

/// A test with its own scratch folder (per process and test name), removed afterwards.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("han_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
};

}  // namespace han::test
