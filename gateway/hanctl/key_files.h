// File I/O for keys and typed data used by hanctl: the gateway library's key files (keystores and password
// files read only at owner-only modes through one descriptor, written with O_EXCL at 0600) as ExitErrors,
// passwords from the terminal without echo, JSON from a file or stdin (`-`).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/keystore.h"
#include "han/gateway/key_files.h"

namespace hanctl {

using han::gateway::SecretString;

/// Reads a password file: its content without one trailing newline. Throws ExitError when unreadable or empty.
SecretString read_password_file(const std::filesystem::path& path);
/// Prompts on /dev/tty without echo (twice when `confirm`). Throws ExitError when there is no terminal.
SecretString prompt_password(const std::string& prompt, bool confirm);

/// Reads and decrypts a keystore file (mode 0600 enforced). Errors never contain the password.
han::PrivateKey load_keystore(const std::filesystem::path& path, const SecretString& password);
/// Writes `content` to a new file with mode 0600; refuses to overwrite an existing file.
void write_new_private_file(const std::filesystem::path& path, const std::string& content);

/// Reads a whole file, or stdin for "-".
std::string read_input(const std::string& file);
/// Parses JSON from a file or stdin; ExitError naming the file on malformed JSON.
nlohmann::json read_json(const std::string& file);

}  // namespace hanctl
