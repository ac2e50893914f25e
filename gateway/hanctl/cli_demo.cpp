// hanctl demo: the gateway's main job on its embedded defaults, through the episode pipeline. Opens (on
// first run: creates) the gateway state in DIR/han-gateway, binds a development capture device to a
// development contributor, submits the bundled walk signed by the device key, and prints the answer with
// the check that its signature recovers the oracle.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/eip712/random.h"
#include "han/gateway/key_files.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"
#include "han/validator/motion_io.h"
#include "key_files.h"

namespace hanctl {
namespace {

namespace fs = std::filesystem;
namespace hg = han::gateway;
using nlohmann::json;

struct DemoOptions {
  std::string data_dir;
  std::string config;
  std::string motion = std::string(HAN_ROBOTS_DIR) + "/unitree_g1/samples/walk_0.5.csv";
  std::string task = "walk_forward";
};

// The development contributor wallet and capture device: keys derived from a random seed kept (0600) in
// the private folder, so every run submits as the same contributor through the same device.
struct DevIdentities {
  han::PrivateKey contributor;
  han::PrivateKey device;
};

DevIdentities dev_identities(const hg::GatewayPaths& paths) {
  const std::string seed_file = (fs::path(paths.private_dir) / "demo.seed").string();
  if (!fs::exists(fs::symlink_status(seed_file))) {
    std::array<std::uint8_t, 32> raw{};
    han::random_bytes(raw);
    write_new_private_file(seed_file, han::to_hex(raw));
    han::secure_wipe(raw.data(), raw.size());
  }
  const std::string seed = take(hg::read_private_file(seed_file), 2, "demo seed");
  auto derive = [&](std::string_view role) {
    return take(han::PrivateKey::from_bytes(han::keccak256(seed + ":" + std::string(role)).view()), 2, "demo key");
  };
  return {derive("contributor"), derive("device")};
}

// The device is bound once; a later run finds the binding.
void bind_device(han::registry::Registry& reg, const DevIdentities& ids) {
  const auto bound = take(reg.device_contributor(ids.device.address()), 2, "device lookup");
  if (bound && *bound == ids.contributor.address()) return;
  const han::eip712::DeviceBinding b{ids.device.address(), ids.contributor.address(), unix_now_s()};
  const auto sig = han::sign_digest(ids.contributor, han::eip712::digest(b, reg.config().domain));
  take(reg.bind_device(b, sig), 2, "binding the development device");
}

// The request an ingestion pipeline would send: the motion, the device's EpisodeSubmission signature and
// SAMPLE upstream scores (no scorer feeds the demo).
json episode_request(const DemoOptions& o, const hg::Pipeline& p, const DevIdentities& ids) {
  han::validator::MotionLimits limits;
  limits.expected_joints = static_cast<int>(p.gate().robot().profile.joints.size());
  const auto motion = take(han::validator::read_motion_file(o.motion, std::nullopt, std::nullopt, limits), 2, o.motion);
  const han::eip712::EpisodeSubmission s{han::validator::episode_hash(motion), ids.contributor.address(),
                                         han::eip712::task_id(o.task), unix_now_s()};
  json scores = json::object();
  for (const auto& [name, w] : p.config().quality.score_weights) scores[name] = 0.87;
  json r = {{"robot", p.config().robot},
            {"task", o.task},
            {"contributor", ids.contributor.address().checksummed()},
            {"capturedAt", s.captured_at},
            {"episodeHash", s.episode_hash.hex()},
            {"submissionSignature", han::sign_digest(ids.device, han::eip712::digest(s, p.registry().config().domain)).hex()},
            {"scores", scores},
            {"diversity", 0.5},
            {"source", "hanctl demo"}};
  if (fs::path(o.motion).extension() == ".csv") {
    r["motionCsv"] = han::validator::write_motion_csv(motion);
    r["fps"] = motion.fps;
  } else {
    r["motion"] = json::parse(han::validator::write_motion_json(motion));
  }
  return r;
}

void run_demo(const DemoOptions& o) {
  const auto config = take(hg::load_gateway_config(o.config), 2, "configuration");
  auto gw = take(hg::open_gateway(o.data_dir, config), 2, "cannot open the gateway in " + o.data_dir);
  for (const auto& note : gw.notes) std::cerr << "demo: " << note << "\n";
  const DevIdentities ids = dev_identities(gw.paths);
  bind_device(*gw.registry, ids);
  const hg::Answer a = gw.pipeline->submit_episode(episode_request(o, *gw.pipeline, ids));
  if (a.status != 200 && a.status != 201) {
    throw ExitError{1, "the gateway answered " + std::to_string(a.status) + ": " + a.body.dump()};
  }
  const auto digest = take(han::Bytes32::from_hex(a.body["digest"].get<std::string>()), 2, "digest");
  const auto sig = take(han::Signature::from_hex(a.body["signatures"][0].get<std::string>()), 2, "signature");
  const auto signer = take(han::recover_signer(digest, sig), 2, "signature");
  if (signer.checksummed() != gw.oracle_address) throw ExitError{1, "the attestation does not recover the oracle"};
  json out = a.body;
  out["status"] = a.status;
  out["note"] = "attestation of " + o.motion + " through the gateway pipeline; the upstream scores are SAMPLE "
                "values; signed by the development oracle key in " + gw.paths.private_dir;
  out["signature"] = sig.hex();
  out["signer"] = signer.checksummed();
  out["device"] = ids.device.address().checksummed();
  out["verified"] = true;
  std::cout << out.dump(2) << "\n";
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo",
                                 "Submit a bundled motion through the episode pipeline (gate, attestation, log) with a "
                                 "development oracle key and device (created on first run)");
  auto o = std::make_shared<DemoOptions>();
  cmd->add_option("--data-dir", o->data_dir, "Folder for the gateway state (kept in its private han-gateway/ subfolder)")
      ->required();
  cmd->add_option("--config", o->config, "Gateway config (default: the project's config/gateway.toml)");
  cmd->add_option("--motion", o->motion, "Motion file to submit (default: the bundled 0.5 m/s walk)");
  cmd->add_option("--task", o->task, "Canonical task name (taskId = keccak256 of it; default walk_forward)");
  cmd->callback([=] { run_demo(*o); });
}

}  // namespace hanctl
