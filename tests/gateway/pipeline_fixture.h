// Shared helpers for the pipeline tests: a real SQLite file in a temp folder, the real gate, a test oracle
// key, a bound development device, and signed episode requests built from the bundled walk.
#pragma once

#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"
#include "han/validator/gate_setup.h"
#include "han/validator/motion_io.h"

namespace han::gateway::testing {

using nlohmann::json;

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "han_pipeline_XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline constexpr std::uint64_t kNow = 1'780'000'000;  // 2026-05-28

inline PrivateKey key_from_seed(std::string_view seed) { return PrivateKey::from_bytes(keccak256(seed).view()).value(); }

inline GatewayConfig test_config() {
  GatewayConfig c;
  c.registry.ledger.tge_time = kNow - 30 * 86400;
  c.quality.score_weights = {{"V1", 0.5}, {"V2", 0.5}};
  return c;
}

/// The gate is loaded once per test program (model loading costs a little; runs are what cost seconds).
inline std::shared_ptr<const validator::Gate> shared_gate() {
  static const auto gate = std::make_shared<const validator::Gate>(validator::load_gate("", "unitree_g1", "").value());
  return gate;
}

/// The first `frames` frames of the bundled walk (all of it for 0), as CSV text.
inline std::string walk_csv(std::size_t frames = 0) {
  std::ifstream in(std::string(HAN_SOURCE_DIR) + "/robots/unitree_g1/samples/walk_0.5.csv");
  std::string line, out;
  for (std::size_t n = 0; std::getline(in, line) && (frames == 0 || n < frames); ++n) out += line + "\n";
  return out;
}

inline Bytes32 csv_hash(const std::string& csv) {
  validator::MotionLimits limits;
  return validator::episode_hash(validator::parse_motion_csv(csv, 30, limits).value());
}

/// A pipeline over a fresh database, with its contributor and bound device.
struct PipelineHarness {
  TempDir dir;
  GatewayConfig config;
  std::shared_ptr<registry::Registry> registry;
  PrivateKey oracle = key_from_seed("oracle");
  std::shared_ptr<OracleSigner> signer;
  PrivateKey contributor = key_from_seed("contributor");
  PrivateKey device = key_from_seed("device");
  std::uint64_t now = kNow;
  std::unique_ptr<Pipeline> pipeline;

  /// `cosigner`: a `hanctl serve --cosigner` pipeline (its log copy in the temp folder) holding no binding.
  explicit PipelineHarness(GatewayConfig c = test_config(), bool cosigner = false) : config(std::move(c)) {
    registry = registry::Registry::open(dir.file("r.db"), config.registry).value();
    std::vector<PrivateKey> keys;
    keys.push_back(key_from_seed(cosigner ? "cosigner" : "oracle"));
    signer = OracleSigner::from_keys(std::move(keys));
    pipeline = make_pipeline(signer, cosigner ? QuorumRole{nullptr, dir.file("cosigned_log.bin")} : QuorumRole{});
    if (!cosigner) bind(device, contributor);
  }

  std::unique_ptr<Pipeline> make_pipeline(std::shared_ptr<OracleSigner> s, QuorumRole quorum = {}) {
    return Pipeline::create({config, registry, shared_gate(), std::move(s), [this] { return now; }}, std::move(quorum))
        .value();
  }

  /// The binding of `dev` to `owner` as POST /v1/devices takes it, signed by `signer`.
  json binding_document(const PrivateKey& dev, const PrivateKey& owner, const PrivateKey& signer) const {
    const eip712::DeviceBinding b{dev.address(), owner.address(), now - 3600};
    const auto& domain = registry->config().domain;
    return {{"typedData", eip712::to_typed_data(b, domain)}, {"signature", sign_digest(signer, eip712::digest(b, domain)).hex()}};
  }

  void bind(const PrivateKey& dev, const PrivateKey& owner) {
    const eip712::DeviceBinding b{dev.address(), owner.address(), now - 3600};
    ASSERT_TRUE(registry->bind_device(b, sign_digest(owner, eip712::digest(b, registry->config().domain))).ok());
  }

  /// A complete request for `csv`, signed by `dev` over (hash, contributor, task, capturedAt).
  json request(const std::string& csv, std::uint64_t captured_at, const PrivateKey& dev) const {
    const Bytes32 hash = csv_hash(csv);
    const eip712::EpisodeSubmission s{hash, contributor.address(), eip712::task_id("walk_forward"), captured_at};
    return {{"robot", "unitree_g1"},
            {"task", "walk_forward"},
            {"contributor", contributor.address().checksummed()},
            {"capturedAt", captured_at},
            {"motionCsv", csv},
            {"fps", 30},
            {"episodeHash", hash.hex()},
            {"submissionSignature", sign_digest(dev, eip712::digest(s, registry->config().domain)).hex()},
            {"scores", {{"V1", 0.9}, {"V2", 0.7}}},
            {"diversity", 0.4}};
  }
  json request(const std::string& csv) const { return request(csv, now - 60, device); }

  /// The first column of the first row `sql` selects, read by `column`; `none` when it selects no row.
  template <typename T>
  T first_value(const std::string& sql, T (*column)(sqlite3_stmt*, int), T none) const {
    sqlite3* db = nullptr;
    sqlite3_open_v2(dir.file("r.db").c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr);
    const T v = sqlite3_step(st) == SQLITE_ROW ? column(st, 0) : none;
    sqlite3_finalize(st);
    sqlite3_close(db);
    return v;
  }
  std::int64_t count(const std::string& sql) const { return first_value<sqlite3_int64>(sql, sqlite3_column_int64, -1); }
  /// Runs `sql` on the database behind the registry's back (a row as an older version left it); true on success.
  bool exec(const std::string& sql) const {
    sqlite3* db = nullptr;
    sqlite3_open_v2(dir.file("r.db").c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
    const bool ok = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK;
    sqlite3_close(db);
    return ok;
  }
  double real(const std::string& sql) const {
    return first_value(sql, sqlite3_column_double, std::numeric_limits<double>::quiet_NaN());
  }
  /// Row counts of every table a submission may touch, and the log root.
  std::string state() const {
    std::string s;
    for (const char* t : {"episodes", "attestations", "log_leaves", "eligibility", "signing_record", "embeddings",
                          "epoch_capacity", "devices"}) {
      s += std::string(t) + "=" + std::to_string(count(std::string("SELECT COUNT(*) FROM ") + t)) + " ";
    }
    return s + registry->log_root().value().hex();
  }
};

}  // namespace han::gateway::testing
