// Key files: V3 keystores and their password files, read through one descriptor each (O_NOFOLLOW, then
// fstat of that descriptor: no check-then-open race) and only at owner-only modes; written new with O_EXCL
// at 0600. The key and the password never appear in errors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "han/eip712/keystore.h"
#include "han/eip712/result.h"

namespace han::gateway {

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

/// Reads a whole private file: a regular file (not a link), mode 0600 or 0400 (`key_file_mode` naming the
/// mode and the chmod to run), at most `max_bytes` (`key_file_too_large`). `key_file_unreadable` otherwise.
/// The content is not wiped by this function's callers' copies: use it for keystores (encrypted) only.
Result<std::string> read_private_file(const std::string& path, std::size_t max_bytes = 1u << 20);
/// A password file: its content without one trailing newline, under the same checks; `password_empty`.
Result<SecretString> read_password_file(const std::string& path);
/// Prompts on /dev/tty without echo (twice when `confirm`): `no_terminal`, `passwords_differ`, `password_empty`.
Result<SecretString> prompt_password(const std::string& prompt, bool confirm);
/// Reads and decrypts a keystore file. Errors name the file, never the password.
Result<PrivateKey> load_keystore_file(const std::string& path, const SecretString& password);
/// Writes `content` to a new file with mode 0600; refuses to overwrite (`key_file_exists`).
Status write_new_private_file(const std::string& path, std::string_view content);

/// A fresh key in `keystore_path` under a random password written to `password_path` (both new, 0600).
/// Returns the key's address. Scrypt `params` default to the keystore's standard cost.
Result<Address> create_dev_keystore(const std::string& keystore_path, const std::string& password_path,
                                    const eip712::ScryptParams& params = {});

}  // namespace han::gateway
