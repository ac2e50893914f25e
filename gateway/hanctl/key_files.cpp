#include "key_files.h"

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "han/eip712/json_strict.h"

namespace hanctl {
namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const han::Error& e) { throw ExitError{2, e.detail}; }
}  // namespace

SecretString read_password_file(const fs::path& path) {
  auto pw = han::gateway::read_password_file(path.string());
  if (!pw) fail(pw.error());
  return std::move(*pw);
}

SecretString prompt_password(const std::string& prompt, bool confirm) {
  auto pw = han::gateway::prompt_password(prompt, confirm);
  if (!pw) fail(pw.error());
  return std::move(*pw);
}

han::PrivateKey load_keystore(const fs::path& path, const SecretString& password) {
  auto key = han::gateway::load_keystore_file(path.string(), password);
  if (!key) {
    const auto& e = key.error();
    throw ExitError{2, e.code + ": " + e.detail};
  }
  return std::move(key).value();
}

void write_new_private_file(const fs::path& path, const std::string& content) {
  if (auto s = han::gateway::write_new_private_file(path.string(), content); !s) fail(s.error());
}

std::string read_input(const std::string& file) {
  std::ostringstream ss;
  if (file == "-") {
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ExitError{2, "cannot read " + file};
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const std::string& file) {
  auto doc = han::eip712::parse_json_strict(read_input(file));  // its errors never quote the input
  if (!doc) throw ExitError{2, (file == "-" ? std::string("stdin") : file) + ": invalid JSON: " + describe(doc.error())};
  return std::move(*doc);
}

}  // namespace hanctl
