// hanctl tx-sign: sign an EIP-1559 (type 2) transaction described as JSON with a keystore key.
#include <iostream>

#include "commands.h"
#include "crypto_commands.h"
#include "han/eip712/transaction.h"
#include "key_files.h"

namespace hanctl {
namespace {

using nlohmann::json;

// A quantity as a JSON number, a decimal string or a 0x-hex string (as JSON-RPC writes them).
han::uint256 quantity(const json& tx, const char* key, bool required = true) {
  if (!tx.contains(key) || tx[key].is_null()) {
    if (required) throw ExitError{2, std::string("transaction: missing ") + key};
    return 0;
  }
  const json& v = tx[key];
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.starts_with("0x") && s.size() > 2 && s.size() <= 66 &&
        s.find_first_not_of("0123456789abcdefABCDEF", 2) == std::string::npos)
      return han::uint256(s);
    if (auto d = han::parse_uint256_decimal(s)) return *d;
  }
  throw ExitError{2, std::string("transaction: ") + key + " must be a non-negative integer"};
}

std::uint64_t quantity64(const json& tx, const char* key) {
  han::uint256 v = quantity(tx, key);
  if (v > std::numeric_limits<std::uint64_t>::max())
    throw ExitError{2, std::string("transaction: ") + key + " too large"};
  return static_cast<std::uint64_t>(v);
}

han::Address address(const json& v, const std::string& what) {
  auto a =
      v.is_string() ? han::Address::parse(v.get<std::string>()) : han::make_error("invalid_address", "not a string");
  if (!a) throw ExitError{2, "transaction: " + what + ": " + describe(a.error())};
  return *a;
}

std::vector<han::tx::AccessListEntry> access_list(const json& tx) {
  std::vector<han::tx::AccessListEntry> out;
  if (!tx.contains("accessList")) return out;
  for (const auto& e : tx["accessList"]) {
    han::tx::AccessListEntry entry{address(e.value("address", json()), "accessList address"), {}};
    for (const auto& k : e.value("storageKeys", json::array())) {
      auto key = k.is_string() ? han::Bytes32::from_hex(k.get<std::string>()) : han::make_error("invalid_hex", "");
      if (!key) throw ExitError{2, "transaction: storage keys must be 32-byte hex"};
      entry.storage_keys.push_back(*key);
    }
    out.push_back(std::move(entry));
  }
  return out;
}

han::tx::Eip1559Transaction parse_tx(const json& tx) {
  if (!tx.is_object()) throw ExitError{2, "transaction must be a JSON object"};
  han::tx::Eip1559Transaction t;
  t.chain_id = quantity(tx, "chainId");
  t.nonce = quantity64(tx, "nonce");
  t.max_priority_fee_per_gas = quantity(tx, "maxPriorityFeePerGas");
  t.max_fee_per_gas = quantity(tx, "maxFeePerGas");
  t.gas_limit = quantity64(tx, "gasLimit");
  if (tx.contains("to") && !tx["to"].is_null()) t.to = address(tx["to"], "to");
  t.value = quantity(tx, "value", false);
  if (tx.contains("data")) {
    auto data =
        tx["data"].is_string() ? han::from_hex(tx["data"].get<std::string>()) : han::make_error("invalid_hex", "");
    if (!data) throw ExitError{2, "transaction: data must be 0x-hex"};
    t.data = *data;
  }
  t.access_list = access_list(tx);
  return t;
}

}  // namespace

void register_tx_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("tx-sign",
                                 "Sign an EIP-1559 transaction (JSON fields as in JSON-RPC); prints raw, hash, from");
  auto file = std::make_shared<std::string>();
  auto keystore = std::make_shared<std::string>();
  auto pw = std::make_shared<std::string>();
  cmd->add_option("FILE", *file,
                  "JSON {chainId, nonce, maxPriorityFeePerGas, maxFeePerGas, gasLimit, to, value, data, accessList}, "
                  "or - for stdin")
      ->required();
  cmd->add_option("--keystore", *keystore, "V3 keystore file (mode 0600)")->required();
  cmd->add_option("--password-file", *pw, "File holding the keystore password")->required();
  cmd->callback([=] {
    han::tx::Eip1559Transaction t = parse_tx(read_json(*file));
    han::PrivateKey key = load_keystore(*keystore, read_password_file(*pw));
    han::tx::SignedTransaction s = han::tx::sign(t, key);
    std::cout << json{{"raw", han::to_hex(s.raw())},
                      {"hash", s.hash().hex()},
                      {"signingHash", t.signing_hash().hex()},
                      {"from", key.address().checksummed()}}
                     .dump(2)
              << "\n";
  });
}

}  // namespace hanctl
