// File I/O for keys and typed data used by hanctl: keystores read only at mode 0600 and written with
// O_EXCL at 0600, passwords from files or the terminal without echo, JSON from a file or stdin (`-`).
// The eip712 library stays pure; everything touching the file system lives here.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/keystore.h"

namespace hanctl {

/// A password held in memory only as long as needed: one heap buffer (no small-string copies), wiped on
/// destruction. Never printed. Callers wipe whatever buffer they built it from.
class SecretString {
 public:
  SecretString() = default;
  explicit SecretString(std::string_view s) : s_(s.begin(), s.end()) {}
  SecretString(SecretString&& o) noexcept = default;  // a vector move hands over the buffer itself
  SecretString& operator=(SecretString&&) = delete;
  SecretString(const SecretString&) = delete;
  SecretString& operator=(const SecretString&) = delete;
  ~SecretString();

  std::string_view view() const { return {s_.data(), s_.size()}; }
  bool empty() const { return s_.empty(); }

 private:
  std::vector<char> s_;
};

/// Reads a password file: its content without one trailing newline. Throws ExitError when unreadable or empty.
SecretString read_password_file(const std::filesystem::path& path);
/// Prompts on /dev/tty without echo (twice when `confirm`). Throws ExitError when there is no terminal.
SecretString prompt_password(const std::string& prompt, bool confirm);

/// Throws ExitError unless `path` is a regular file with mode 0600 (owner read/write only).
void require_mode_0600(const std::filesystem::path& path);
/// Reads and decrypts a keystore file (mode 0600 enforced). Errors never contain the password.
han::PrivateKey load_keystore(const std::filesystem::path& path, const SecretString& password);
/// Writes `content` to a new file with mode 0600; refuses to overwrite an existing file.
void write_new_private_file(const std::filesystem::path& path, const std::string& content);

/// Reads a whole file, or stdin for "-".
std::string read_input(const std::string& file);
/// Parses JSON from a file or stdin; ExitError naming the file on malformed JSON.
nlohmann::json read_json(const std::string& file);

}  // namespace hanctl
