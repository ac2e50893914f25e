// hanctl demo: the gateway's main job on its embedded defaults, until the HTTP gateway exists. Creates a
// development oracle keystore on first run, runs the physics gate on a bundled motion, builds the
// MotionAttestation from the gate's numbers, signs it under the default domain, verifies it by recovery,
// and prints the result.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "crypto_commands.h"
#include "han/eip712/hash.h"
#include "han/eip712/keystore.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/random.h"
#include "han/validator/gate.h"
#include "han/validator/motion_io.h"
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

namespace hv = han::validator;

struct DemoOptions {
  std::string data_dir;
  std::string motion = std::string(HAN_ROBOTS_DIR) + "/unitree_g1/samples/walk_0.5.csv";
  std::string task = "walk_forward";
  han::eip712::Domain domain;
};

// The physics gate on the bundled (or given) motion, with the project's robot and gate config.
hv::GateResult run_gate_on(const std::string& motion_file) {
  auto robot = hv::load_robot(HAN_ROBOTS_DIR, "unitree_g1");
  if (!robot) throw ExitError{2, "cannot load robot: " + describe(robot.error())};
  auto config = hv::load_gate_config(hv::default_gate_config_path());
  if (!config) throw ExitError{2, "bad gate config: " + describe(config.error())};
  hv::MotionLimits limits;
  limits.expected_joints = static_cast<int>(robot->profile.joints.size());
  auto motion = hv::read_motion_file(motion_file, std::nullopt, std::nullopt, limits);
  if (!motion) throw ExitError{1, "cannot read motion " + motion_file + ": " + describe(motion.error())};
  auto gate = hv::Gate::create(*robot, *config);
  if (!gate) throw ExitError{2, describe(gate.error())};
  hv::GateOptions options;
  options.keep_series = false;
  auto result = gate->run(*motion, options);
  if (!result) throw ExitError{1, "gate could not run: " + describe(result.error())};
  return std::move(*result);
}

// The gate supplies the physics, hash and validatorId; the contributor and the upstream quality score are
// SAMPLE values (no ingestion pipeline feeds the demo).
han::eip712::MotionAttestation attestation_for(const hv::GateResult& r, const std::string& task) {
  using namespace han::eip712;
  MotionAttestation a;
  a.episode_hash = *han::Bytes32::from_hex(r.episode_hash);
  a.contributor = *han::Address::parse("0x70997970C51812dc3A010C7d01b50e0d17dc79C8");
  a.task_id = task_id(task);
  a.quality_bps = quality_bps(0.87);
  a.physics = PhysicsMetrics::from_gate(r.survived, r.tracked_s, r.mpjpe_mm, r.foot_skate_cm_s, r.residual_g_mean,
                                        r.assist_g_mean);
  a.band = static_cast<std::uint8_t>(r.band);
  a.validator_id = *han::Bytes32::from_hex(r.validator_id);
  a.timestamp = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  return a;
}

json gate_summary(const hv::GateResult& r) {
  return {{"survived", r.survived}, {"tracked_s", r.tracked_s},     {"mpjpe_mm", r.mpjpe_mm},
          {"band", r.band},         {"band_name", r.band_name},     {"foot_skate_cm_s", r.foot_skate_cm_s},
          {"residual_g_mean", r.residual_g_mean}, {"assist_g_mean", r.assist_g_mean}, {"reasons", r.reasons}};
}

void run_demo(const DemoOptions& o) {
  const fs::path dir = o.data_dir;
  const han::eip712::Domain& domain = o.domain;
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

  const hv::GateResult gate = run_gate_on(o.motion);
  auto attestation = attestation_for(gate, o.task);
  json typed = to_typed_data(attestation, domain);
  han::Bytes32 digest = han::eip712::digest(attestation, domain);
  han::Signature sig = han::sign_digest(key, digest);
  Verification v = verify_typed(typed, sig.hex(), key.address().checksummed());
  if (!v.valid) throw ExitError{1, "demo signature failed to verify: " + v.reason};
  json out = {{"note", "attestation of " + o.motion + " from the embedded gate; contributor and quality are SAMPLE "
                       "values; signed by the development key in " + dir.string()},
              {"gate", gate_summary(gate)},
              {"typedData", typed},
              {"digest", digest.hex()},
              {"signature", sig.hex()},
              {"signer", v.signer->checksummed()},
              {"verified", true}};
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo",
                                 "Run the gate on a bundled motion, then sign and verify its MotionAttestation with a "
                                 "development keystore (created on first run)");
  auto o = std::make_shared<DemoOptions>();
  auto chain = std::make_shared<std::string>(han::to_decimal(han::eip712::Domain{}.chain_id));
  auto contract = std::make_shared<std::string>(han::Address{}.checksummed());
  cmd->add_option("--data-dir", o->data_dir, "Folder for the development keystore and its password")->required();
  cmd->add_option("--motion", o->motion, "Motion file to validate (default: the bundled 0.5 m/s walk)");
  cmd->add_option("--task", o->task, "Canonical task name (taskId = keccak256 of it; default walk_forward)");
  cmd->add_option("--chain-id", *chain, "Domain chainId (default 84532, Base Sepolia)");
  cmd->add_option("--verifying-contract", *contract, "Domain verifyingContract (default the zero address)");
  cmd->callback([=] {
    auto chain_id = han::parse_uint256_decimal(*chain);
    auto address = han::Address::parse(*contract);
    if (!chain_id) throw ExitError{2, "--chain-id: " + describe(chain_id.error())};
    if (!address) throw ExitError{2, "--verifying-contract: " + describe(address.error())};
    o->domain.chain_id = *chain_id;
    o->domain.verifying_contract = *address;
    run_demo(*o);
  });
}

}  // namespace hanctl
