// Internal to hanctl's crypto group (cli_crypto.cpp, cli_demo.cpp, cli_tx.cpp): shared helpers and the
// per-file registration functions that register_crypto_commands() calls.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"
#include "han/eip712/result.h"
#include "han/eip712/secp256k1.h"
#include "commands.h"  // describe()

namespace hanctl {

/// {"code","field","detail"} for batch output lines.
nlohmann::json error_json(const han::Error& e);

/// The result of verifying one signature over one typed-data document.
struct Verification {
  bool valid = false;
  std::optional<han::Address> signer;
  std::string reason;
  nlohmann::json to_json() const;
};
Verification verify_typed(const nlohmann::json& typed_data, const std::string& signature_hex,
                          const std::optional<std::string>& expect_signer);

void register_demo_command(CLI::App& app);
void register_tx_commands(CLI::App& app);

}  // namespace hanctl
