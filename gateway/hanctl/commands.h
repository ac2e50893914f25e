// hanctl subcommand groups. Each group lives in its own file and adds its subcommands to the app.
#pragma once

#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "han/eip712/result.h"
#include "han/eip712/secp256k1.h"

namespace hanctl {

/// keygen, hash-typed, sign-typed, verify, demo (cli_crypto.cpp).
void register_crypto_commands(CLI::App& app);
/// log root|prove|verify, db check (cli_log.cpp).
void register_log_commands(CLI::App& app);
/// eval: the gate on a folder of motions (cli_eval.cpp).
void register_eval_commands(CLI::App& app);
/// hash-motion, segment (cli_motion.cpp).
void register_motion_commands(CLI::App& app);
/// validate (cli_validate.cpp).
void register_validate_commands(CLI::App& app);
/// chain publish|status: checkpoint anchoring on ProofRegistry (cli_chain.cpp).
void register_chain_commands(CLI::App& app);
/// audit: reconcile a registry with the oracle set and on-chain anchors (cli_audit.cpp).
void register_audit_commands(CLI::App& app);
/// zoo: writes the labelled motion zoo (cli_zoo.cpp).
void register_zoo_commands(CLI::App& app);
/// serve: the HTTP gateway (cli_serve.cpp).
void register_serve_commands(CLI::App& app);
/// apikey create|revoke (cli_apikey.cpp).
void register_apikey_commands(CLI::App& app);

/// One line for a library error: "code at field: detail".
inline std::string describe(const han::Error& e) {
  return e.code + (e.field.empty() ? "" : " at " + e.field) + (e.detail.empty() ? "" : ": " + e.detail);
}

/// Thrown by a subcommand to exit with `code` after printing `message` to stderr.
struct ExitError {
  int code;
  std::string message;
};

/// The value of a library result, or an ExitError with `code` and the error described (after
/// "`context`: " when a context is given). One helper for every subcommand group, so that every hanctl
/// error reads the same way.
template <typename T>
T take(han::Result<T> r, int code, std::string_view context = {}) {
  if (!r) throw ExitError{code, (context.empty() ? "" : std::string(context) + ": ") + describe(r.error())};
  return std::move(r).value();
}

/// Seconds since the Unix epoch: the time stamps hanctl gives bindings, API keys and checkpoints.
inline std::uint64_t unix_now_s() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

/// A comma-separated list of addresses (--oracles A,B,C); exits 2 naming `option` on a bad one.
inline std::vector<han::Address> parse_address_list(const std::string& list, const std::string& option) {
  std::vector<han::Address> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    out.push_back(take(han::Address::parse(item), 2, option));
  }
  return out;
}

}  // namespace hanctl
