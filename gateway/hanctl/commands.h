// hanctl subcommand groups. Each group lives in its own file and adds its subcommands to the app.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace hanctl {

/// keygen, hash-typed, sign-typed, verify, demo (cli_crypto.cpp).
void register_crypto_commands(CLI::App& app);
/// log root|prove|verify, db check (cli_log.cpp).
void register_log_commands(CLI::App& app);
/// hash-motion (cli_motion.cpp).
void register_motion_commands(CLI::App& app);
/// validate (cli_validate.cpp).
void register_validate_commands(CLI::App& app);
/// zoo: writes the labelled motion zoo (cli_zoo.cpp).
void register_zoo_commands(CLI::App& app);

/// Thrown by a subcommand to exit with `code` after printing `message` to stderr.
struct ExitError {
  int code;
  std::string message;
};

}  // namespace hanctl
