// open_gateway: a data dir's private state folder, database, oracle key, gate and pipeline.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "cosign_client.h"
#include "han/gateway/key_files.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"
#include "han/validator/gate_setup.h"

namespace han::gateway {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPrivateDir = "han-gateway";

// The private folder: made 0700 when absent; when present it must be ours and closed to others. An
// existing folder's mode is never changed (DIR may be /tmp).
Status ensure_private_dir(const std::string& data_dir, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(data_dir, ec);
  if (ec) return make_error("data_dir_unusable", "cannot create " + data_dir + ": " + ec.message(), "data_dir");
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
    return make_error("data_dir_unusable", "cannot create " + dir, "data_dir");
  }
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    return make_error("data_dir_unusable", dir + " is not a folder", "data_dir");
  }
  if (st.st_uid != ::geteuid() || (st.st_mode & 077) != 0) {
    return make_error("data_dir_unusable", dir + " must be owned by this user with no group or other access", "data_dir");
  }
  return ok_status();
}

// Development mode makes a keystore on first run; otherwise the operator put one there.
Result<std::shared_ptr<OracleSigner>> oracle_key(const GatewayPaths& p, const GatewayConfig& config,
                                                 std::vector<std::string>& notes) {
  const bool have_keystore = fs::exists(fs::symlink_status(p.keystore));
  if (!have_keystore) {
    if (!config.development) {
      return make_error("no_oracle_key", "no oracle keystore at " + p.keystore + " (outside development mode the "
                                         "operator provides it)", "keystore");
    }
    if (fs::exists(fs::symlink_status(p.password))) {
      return make_error("no_oracle_key", p.password + " exists without a keystore; remove it or restore the keystore",
                        "keystore");
    }
    // A development key: a lighter scrypt cost than the production default, it only ever signs test data.
    auto address = create_dev_keystore(p.keystore, p.password, eip712::ScryptParams{16384, 8, 1});
    if (!address) return address.error();
    notes.push_back("created development keystore " + p.keystore + " (address " + address->checksummed() + ")");
  }
  return OracleSigner::from_keystore(p.keystore, p.password);
}

}  // namespace

GatewayPaths gateway_paths(const std::string& data_dir) {
  const fs::path dir = fs::path(data_dir) / kPrivateDir;
  return {dir.string(), (dir / "registry.db").string(), (dir / "oracle.keystore.json").string(),
          (dir / "oracle.password").string(), (dir / "cosigned_log.bin").string()};
}

Result<GatewayHandle> open_gateway(const std::string& data_dir, const GatewayConfig& config, bool cosigner,
                                   const std::string& database) {
  if (auto c = check_gateway_config(config); !c) return c.error();
  if (cosigner && config.chain.enabled) {  // its leader anchors the log; a second sender would race its nonces
    return make_error("config_invalid", "chain.enabled: a co-signer never anchors checkpoints (its leader does); "
                      "set chain.enabled = false (HAN_CHAIN_ENABLED=false) for --cosigner", "chain.enabled");
  }
  GatewayHandle h;
  h.paths = gateway_paths(data_dir);
  if (auto s = ensure_private_dir(data_dir, h.paths.private_dir); !s) return s.error();
  auto signer = oracle_key(h.paths, config, h.notes);
  if (!signer) return signer.error();
  h.signer = *signer;
  h.oracle_address = h.signer->addresses().front().checksummed();
  if (!database.empty()) h.paths.database = database;
  const bool fresh_db = database.empty() && !fs::exists(h.paths.database);
  auto reg = registry::Registry::open(h.paths.database, config.registry);
  if (!reg) return reg.error();
  h.registry = std::move(*reg);
  if (auto pinned = h.registry->pin_oracle_signers(h.signer->addresses()); !pinned) return pinned.error();
  if (fresh_db) h.notes.push_back("created registry database " + h.paths.database);
  auto gate = validator::load_gate(config.robots_dir, config.robot, config.gate_config_path);
  if (!gate) return gate.error();
  h.gate = std::make_shared<const validator::Gate>(std::move(*gate));
  QuorumRole role;
  if (cosigner) {
    role.cosign_log_path = h.paths.cosign_log;
  } else if (!config.quorum.cosigners.empty() || config.quorum.m > 1) {
    auto client = CosignClient::create(config.quorum, h.signer->addresses().front());
    if (!client) return client.error();
    role.cosigners = std::move(*client);
  }
  auto pipeline = Pipeline::create({config, h.registry, h.gate, h.signer, {}}, std::move(role));
  if (!pipeline) return pipeline.error();
  h.pipeline = std::move(*pipeline);
  return h;
}

}  // namespace han::gateway
