// hanctl keygen, hash-typed, sign-typed, verify: EIP-712 typed data with standard keystores.
#include <iostream>

#include "commands.h"
#include "crypto_commands.h"
#include "han/eip712/json_strict.h"
#include "han/eip712/keystore.h"
#include "han/eip712/typed_data.h"
#include "han/registry/quorum.h"
#include "key_files.h"

namespace hanctl {
namespace {

using nlohmann::json;

json hashes_json(const han::eip712::TypedDataHashes& h) {
  return {
      {"domainSeparator", h.domain_separator.hex()}, {"structHash", h.struct_hash.hex()}, {"digest", h.digest.hex()}};
}

json sign_json(const json& doc, const han::PrivateKey& key) {
  auto h = han::eip712::hash_typed_data(doc);
  if (!h) return {{"error", error_json(h.error())}};
  han::Signature sig = han::sign_digest(key, h->digest);
  return {{"digest", h->digest.hex()}, {"signature", sig.hex()}, {"signer", key.address().checksummed()}};
}

// Runs `one` on every JSON line of stdin, printing one JSON line each; bad lines give {"error":…}.
template <typename F>
void for_each_stdin_line(F one) {
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    auto doc = han::eip712::parse_json_strict(line);  // never throws: 1e999 is an error for this line only
    std::cout << (doc ? one(*doc) : json{{"error", error_json(doc.error())}}).dump() << "\n";
  }
  std::cout.flush();
}

void keygen(const std::string& out, std::uint64_t n, const std::string& password_file) {
  han::eip712::ScryptParams params;
  params.n = n;
  if (auto st = han::eip712::check_scrypt_params(params); !st) throw ExitError{2, "--scrypt-n: " + st.error().detail};
  if (std::filesystem::exists(out)) throw ExitError{2, out + " exists already; refusing to overwrite a key"};
  constexpr std::uint64_t kWeakBelow = 1u << 17;  // ethers' default N: below it a guessed password is cheap
  if (n < kWeakBelow)
    std::cerr << "keygen: scrypt N = " << n << " is below " << kWeakBelow
              << ": fast to open and to guess a password for; for tests, not for a key that holds value\n";
  SecretString pw =
      password_file.empty() ? prompt_password("New keystore password: ", true) : read_password_file(password_file);
  han::PrivateKey key = han::PrivateKey::generate();
  write_new_private_file(out, han::eip712::encrypt_keystore(key, pw.view(), params).dump(2) + "\n");
  std::cout << key.address().checksummed() << "\n";
}

void add_keygen(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("keygen", "Create a new secp256k1 key in a V3 keystore file (mode 0600); prints its address");
  auto out = std::make_shared<std::string>();
  auto n = std::make_shared<std::uint64_t>(han::eip712::ScryptParams{}.n);
  auto pw = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "Keystore file to create (must not exist)")->required();
  cmd->add_option("--scrypt-n", *n, "scrypt cost N (power of two; default 262144)");
  cmd->add_option("--password-file", *pw, "Read the password from this file instead of the terminal");
  cmd->callback([=] { keygen(*out, *n, *pw); });
}

void add_hash_typed(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("hash-typed", "Print the EIP-712 domainSeparator, structHash and digest of typed data");
  auto file = std::make_shared<std::string>();
  auto batch = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "eth_signTypedData_v4 JSON file, or - for stdin");
  cmd->add_flag("--batch", *batch, "Read one JSON document per stdin line; print one JSON result per line");
  cmd->callback([=] {
    if (*batch) {
      for_each_stdin_line([](const json& doc) {
        auto h = han::eip712::hash_typed_data(doc);
        return h ? hashes_json(*h) : json{{"error", error_json(h.error())}};
      });
      return;
    }
    if (file->empty()) throw ExitError{2, "hash-typed needs FILE (or - for stdin)"};
    auto h = han::eip712::hash_typed_data(read_json(*file));
    if (!h) throw ExitError{1, "invalid typed data: " + describe(h.error())};
    std::cout << hashes_json(*h).dump(2) << "\n";
  });
}

void add_sign_typed(CLI::App& app) {
  auto* cmd = app.add_subcommand("sign-typed", "Sign typed data with a keystore key; prints digest, signature, signer");
  auto file = std::make_shared<std::string>();
  auto keystore = std::make_shared<std::string>();
  auto pw = std::make_shared<std::string>();
  auto batch = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "eth_signTypedData_v4 JSON file, or - for stdin");
  cmd->add_option("--keystore", *keystore, "V3 keystore file (mode 0600)")->required();
  cmd->add_option("--password-file", *pw, "File holding the keystore password")->required();
  cmd->add_flag("--batch", *batch, "Sign one JSON document per stdin line; print one JSON result per line");
  cmd->callback([=] {
    if (!*batch && file->empty()) throw ExitError{2, "sign-typed needs FILE (or - for stdin)"};
    han::PrivateKey key = load_keystore(*keystore, read_password_file(*pw));
    if (*batch) {
      for_each_stdin_line([&](const json& doc) { return sign_json(doc, key); });
      return;
    }
    json result = sign_json(read_json(*file), key);
    if (result.contains("error"))
      throw ExitError{1, "invalid typed data: " + result["error"]["code"].get<std::string>() + " at " +
                             result["error"]["field"].get<std::string>() + ": " +
                             result["error"]["detail"].get<std::string>()};
    std::cout << result.dump(2) << "\n";
  });
}

// The signatures of a served document: "signatures" (the gateway's answer) or one "signature".
std::vector<std::string> document_signatures(const json& doc) {
  std::vector<std::string> out;
  if (doc.contains("signatures") && doc["signatures"].is_array()) {
    for (const auto& s : doc["signatures"]) out.push_back(s.is_string() ? s.get<std::string>() : std::string());
  } else if (doc.contains("signature") && doc["signature"].is_string()) {
    out.push_back(doc["signature"].get<std::string>());
  }
  return out;
}

// {"valid", "signers", "quorum", "reason"?}: m distinct signers of the set, every signature counting.
json verify_quorum(const json& typed_data, const std::vector<std::string>& signatures, const han::registry::OracleSet& set) {
  json out = {{"valid", false}, {"quorum", set.quorum}, {"signers", json::array()}};
  auto refused = [&out](const std::string& why) {
    out["reason"] = why;
    return out;
  };
  auto hashes = han::eip712::hash_typed_data(typed_data);
  if (!hashes) return refused("invalid typed data: " + describe(hashes.error()));
  std::vector<han::Signature> sigs;
  for (std::size_t i = 0; i < signatures.size(); ++i) {
    auto s = han::Signature::from_hex(signatures[i]);
    if (!s) return refused("signatures[" + std::to_string(i) + "]: " + describe(s.error()));
    sigs.push_back(*s);
  }
  for (const auto& a : han::registry::check_quorum(hashes->digest, sigs, set).signers) out["signers"].push_back(a.checksummed());
  auto q = han::registry::require_quorum(hashes->digest, sigs, set);
  out["valid"] = q.ok();
  if (!q) out["reason"] = describe(q.error());
  return out;
}

// A valid signature from an unnamed key proves nothing to a wallet: say so, in the answer and on stderr.
void warn_signer_unchecked(json& out, std::size_t signatures) {
  out["signerChecked"] = false;
  std::cerr << "hanctl verify: the signature is valid but its signer was not checked: give --expect-signer ADDR "
               "or --oracles A,B --quorum M to trust it";
  if (signatures > 1) std::cerr << " (only the first of the document's " << signatures << " signatures was verified)";
  std::cerr << "\n";
}

void add_verify(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify", "Verify an EIP-712 signature; exit 0 with {\"valid\":true,…} or exit 1 with {\"valid\":false,…}");
  auto file = std::make_shared<std::string>();
  auto sig = std::make_shared<std::string>();
  auto expect = std::make_shared<std::string>();
  auto batch = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file,
                  "Typed-data JSON (or - for stdin), or an attestation or checkpoint as the gateway returns it "
                  "({\"typedData\",\"signatures\"} or {\"typedData\",\"signature\"})");
  cmd->add_option("--signature", *sig, "65-byte 0x-hex signature r||s||v");
  cmd->add_option("--expect-signer", *expect, "Also require this signer address");
  cmd->add_flag("--batch", *batch,
                "Read {\"typedData\",\"signature\",\"expectSigner\"?} per stdin line; print one result per line");
  auto oracles = std::make_shared<std::string>();
  auto quorum = std::make_shared<std::size_t>(1);
  cmd->add_option("--oracles", *oracles,
                  "Oracle set (comma-separated): valid only with --quorum distinct signers of it and no other signer");
  cmd->add_option("--quorum", *quorum, "Distinct oracle signatures required (with --oracles)")->capture_default_str();
  cmd->callback([=] {
    auto expected = expect->empty() ? std::nullopt : std::optional<std::string>(*expect);
    if (*batch) {
      for_each_stdin_line([](const json& line) {
        if (!line.is_object() || !line.contains("typedData") || !line.contains("signature") ||
            !line["signature"].is_string())
          return Verification{false, std::nullopt, "invalid_json: need typedData and signature"}.to_json();
        std::optional<std::string> want;
        if (line.contains("expectSigner") && line["expectSigner"].is_string()) want = line["expectSigner"];
        return verify_typed(line["typedData"], line["signature"].get<std::string>(), want).to_json();
      });
      return;
    }
    if (file->empty()) throw ExitError{2, "verify needs FILE (or - for stdin)"};
    json doc = read_json(*file);
    std::vector<std::string> signatures;
    if (!sig->empty()) signatures.push_back(*sig);
    if (doc.is_object() && doc.contains("typedData")) {  // an attestation or checkpoint as the gateway answers it
      if (signatures.empty()) signatures = document_signatures(doc);
      doc = doc["typedData"];
    }
    if (signatures.empty()) throw ExitError{2, "verify needs --signature (or a file with signatures)"};
    if (!oracles->empty()) {
      const han::registry::OracleSet set{parse_address_list(*oracles, "--oracles"), *quorum};
      take(han::registry::check_oracle_set(set), 2, "--oracles/--quorum");
      const json v = verify_quorum(doc, signatures, set);
      std::cout << v.dump(2) << "\n";
      if (!v["valid"].get<bool>()) throw ExitError{1, ""};
      return;
    }
    const std::string signature = signatures.front();
    Verification v = verify_typed(doc, signature, expected);
    json out = v.to_json();
    if (v.valid && !expected) warn_signer_unchecked(out, signatures.size());
    std::cout << out.dump(2) << "\n";
    if (!v.valid) throw ExitError{1, ""};
  });
}

}  // namespace

json error_json(const han::Error& e) { return {{"code", e.code}, {"field", e.field}, {"detail", e.detail}}; }

json Verification::to_json() const {
  json j = {{"valid", valid}};
  if (signer) j["signer"] = signer->checksummed();
  if (!valid) j["reason"] = reason;
  return j;
}

Verification verify_typed(const json& typed_data, const std::string& signature_hex,
                          const std::optional<std::string>& expect_signer) {
  auto hashes = han::eip712::hash_typed_data(typed_data);
  if (!hashes) return {false, std::nullopt, "invalid typed data: " + describe(hashes.error())};
  auto sig = han::Signature::from_hex(signature_hex);
  if (!sig) return {false, std::nullopt, describe(sig.error())};
  auto signer = han::recover_signer(hashes->digest, *sig);
  if (!signer) return {false, std::nullopt, describe(signer.error())};
  if (expect_signer) {
    auto want = han::Address::parse(*expect_signer);
    if (!want) return {false, *signer, "--expect-signer: " + describe(want.error())};
    if (*want != *signer) return {false, *signer, "signer_mismatch: signed by " + signer->checksummed()};
  }
  return {true, *signer, ""};
}

void register_crypto_commands(CLI::App& app) {
  add_keygen(app);
  add_hash_typed(app);
  add_sign_typed(app);
  add_verify(app);
  register_demo_command(app);
  register_tx_commands(app);
}

}  // namespace hanctl
