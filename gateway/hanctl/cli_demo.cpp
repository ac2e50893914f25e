// hanctl demo: the set-up smoke test. Creates a development oracle keystore on first run, signs a sample
// MotionAttestation under the default domain, verifies it by recovery, and prints the result.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "crypto_commands.h"
#include "han/eip712/hash.h"
#include "han/eip712/keystore.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/random.h"
#include "key_files.h"

namespace hanctl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kKeystoreName = "oracle.keystore.json";
constexpr const char* kPasswordName = "oracle.password";

// First run: a random password (never printed) and a fresh key, both files mode 0600.
void create_dev_keystore(const fs::path& keystore, const fs::path& password_file) {
  std::array<std::uint8_t, 24> raw{};
  han::random_bytes(raw);
  std::string text = han::to_hex(raw).substr(2) + "\n";  // 48 hex digits: 192 random bits
  han::secure_wipe(raw.data(), raw.size());
  SecretString password(std::string_view(text).substr(0, text.size() - 1));
  write_new_private_file(password_file, text);
  han::secure_wipe(text.data(), text.size());
  han::PrivateKey key = han::PrivateKey::generate();
  write_new_private_file(keystore, han::eip712::encrypt_keystore(key, password.view()).dump(2) + "\n");
  std::cerr << "demo: created development keystore " << keystore.string() << " (address " << key.address().checksummed()
            << ")\n";
}

han::eip712::MotionAttestation sample_attestation() {
  using namespace han::eip712;
  MotionAttestation a;
  a.episode_hash = han::keccak256(std::string_view("SAMPLE episode bytes (hanctl demo)"));
  a.contributor = *han::Address::parse("0x70997970C51812dc3A010C7d01b50e0d17dc79C8");
  a.task_id = task_id("walk_forward");
  a.quality_bps = quality_bps(0.87);
  a.physics = PhysicsMetrics::from_gate(true, 9.5, 31.2, 1.4, 0.012, 0.0);
  a.band = 1;
  a.validator_id = han::keccak256(std::string_view("SAMPLE validator id (hanctl demo)"));
  a.timestamp = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  return a;
}

void run_demo(const fs::path& dir, const han::eip712::Domain& domain) {
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  const fs::path keystore = dir / kKeystoreName;
  const fs::path password_file = dir / kPasswordName;
  if (!fs::exists(keystore)) {
    if (fs::exists(password_file))
      throw ExitError{2, password_file.string() + " exists without a keystore; remove it or restore the keystore"};
    create_dev_keystore(keystore, password_file);
  }
  require_mode_0600(password_file);
  han::PrivateKey key = load_keystore(keystore, read_password_file(password_file));

  auto attestation = sample_attestation();
  json typed = to_typed_data(attestation, domain);
  han::Bytes32 digest = han::eip712::digest(attestation, domain);
  han::Signature sig = han::sign_digest(key, digest);
  Verification v = verify_typed(typed, sig.hex(), key.address().checksummed());
  if (!v.valid) throw ExitError{1, "demo signature failed to verify: " + v.reason};
  json out = {{"note", "SAMPLE attestation with made-up values, signed by the development key in " + dir.string()},
              {"typedData", typed},
              {"digest", digest.hex()},
              {"signature", sig.hex()},
              {"signer", v.signer->checksummed()},
              {"verified", true}};
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo", "Sign and verify a SAMPLE MotionAttestation with a development keystore (created on first run)");
  auto dir = std::make_shared<std::string>();
  auto chain = std::make_shared<std::string>(han::to_decimal(han::eip712::Domain{}.chain_id));
  auto contract = std::make_shared<std::string>(han::Address{}.checksummed());
  cmd->add_option("--data-dir", *dir, "Folder for the development keystore and its password")->required();
  cmd->add_option("--chain-id", *chain, "Domain chainId (default 84532, Base Sepolia)");
  cmd->add_option("--verifying-contract", *contract, "Domain verifyingContract (default the zero address)");
  cmd->callback([=] {
    han::eip712::Domain domain;
    auto chain_id = han::parse_uint256_decimal(*chain);
    auto address = han::Address::parse(*contract);
    if (!chain_id) throw ExitError{2, "--chain-id: " + describe(chain_id.error())};
    if (!address) throw ExitError{2, "--verifying-contract: " + describe(address.error())};
    domain.chain_id = *chain_id;
    domain.verifying_contract = *address;
    run_demo(*dir, domain);
  });
}

}  // namespace hanctl
