// config/gateway.toml: the shipped file loads; every error names its key; environment overrides;
// quality weights must sum to 1; the ledger config is pinned in the database; open_gateway's data dir.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "han/gateway/config.h"
#include "han/gateway/pipeline.h"
#include "han/gateway/signer.h"
#include "cli_run.h"
#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

std::string refused(std::string_view text, const std::map<std::string, std::string>& env = {}) {
  auto c = parse_gateway_config(text, env, "test.toml");
  if (c) return "loaded";
  EXPECT_EQ(c.error().code, "config_invalid");
  return c.error().field;
}

TEST(GatewayConfig, ShippedFileLoads) {
  auto c = load_gateway_config(default_gateway_config_path());
  ASSERT_TRUE(c.ok()) << c.error().detail;
  EXPECT_TRUE(c->development);
  EXPECT_EQ(c->registry.domain.chain_id, 84532);
  EXPECT_GT(c->registry.ledger.base_capacity, 0u);
  EXPECT_EQ(c->server.listen, "127.0.0.1:8740");
  EXPECT_EQ(c->quality.score_weights.size(), 3u);
  EXPECT_EQ(c->robot, "unitree_g1");
  std::uint32_t sum = 0;
  for (auto b : c->registry.ledger.routing_bps) sum += b;
  EXPECT_EQ(sum, 10000u);
  // The defaults without a file agree on what matters: capacity > 0.
  EXPECT_GT(GatewayConfig{}.registry.ledger.base_capacity, 0u);
}

TEST(GatewayConfig, ErrorsNameTheKey) {
  EXPECT_EQ(refused("[server]\nlisten = \"127.0.0.1:1\"\n"), "loaded");
  EXPECT_EQ(refused("[server]\nlisen = \"x\"\n"), "server.lisen");
  EXPECT_EQ(refused("[sever]\nlisten = \"x\"\n"), "sever");
  EXPECT_EQ(refused("surprise = 1\n"), "surprise");
  EXPECT_EQ(refused("[server]\nio_threads = \"two\"\n"), "server.io_threads");
  EXPECT_EQ(refused("[server]\nio_threads = -1\n"), "server.io_threads");
  EXPECT_EQ(refused("[server]\nio_threads = 0\n"), "server.io_threads");
  EXPECT_EQ(refused("[server]\ncheckpoint_interval_s = 90000\n"), "server.checkpoint_interval_s");
  EXPECT_EQ(refused("[domain]\nverifying_contract = \"0x12\"\n"), "domain.verifying_contract");
  EXPECT_EQ(refused("[ledger]\nburn_mode = \"fire\"\n"), "ledger.burn_mode");
  EXPECT_EQ(refused("[ledger]\nrouting_bps = { burn = 5000 }\n"), "ledger.routing_bps");
  EXPECT_EQ(refused("[ledger]\nrouting_bps = { burn = 5000, moon = 5000 }\n"), "ledger.routing_bps.moon");
  EXPECT_EQ(refused("[ledger]\ncredit_price_wei = 0\n"), "ledger.credit_price_wei");
  EXPECT_EQ(refused("[ledger]\ncredit_price_wei = \"12x\"\n"), "ledger.credit_price_wei");
  EXPECT_EQ(refused("[episodes]\nmax_future_skew_s = 301\n"), "episodes.max_future_skew_s");
  EXPECT_EQ(refused("[quality]\nnovelty_alpha = 0\n"), "quality.novelty_alpha");
  EXPECT_EQ(refused("[quality]\ntask_weights = { walk = -1 }\n"), "quality.task_weights.walk");
  EXPECT_EQ(refused("not toml ["), "");  // a syntax error names the line instead
  // Outside development mode the zero verifyingContract is refused.
  EXPECT_EQ(refused("development = false\n"), "domain.verifying_contract");
  EXPECT_EQ(refused("development = false\n[domain]\nverifying_contract = \"0x00000000000000000000000000000000000000aa\"\n"),
            "loaded");
}

// [chain] (anchoring from serve): off in the shipped file; every field checked, each error naming it.
TEST(GatewayConfig, ChainSectionErrorsNameTheField) {
  auto shipped = load_gateway_config(default_gateway_config_path());
  ASSERT_TRUE(shipped.ok()) << shipped.error().detail;
  EXPECT_FALSE(shipped->chain.enabled);
  EXPECT_EQ(shipped->chain.anchor_interval_s, 3600u);
  EXPECT_EQ(shipped->chain.confirmations, 2u);
  EXPECT_EQ(shipped->chain.resend_after_s, 30u);

  const std::string contract = "0x00000000000000000000000000000000000000aa";
  const std::string domain = "[domain]\nverifying_contract = \"" + contract + "\"\n";
  const std::string on = "[chain]\nenabled = true\n";
  const std::string url = "rpc_url = \"http://127.0.0.1:8545\"\n";
  const std::string keys = "keystore = \"/k.json\"\npassword_file = \"/k.pw\"\n";
  EXPECT_EQ(refused(domain + on + url + keys), "loaded");
  EXPECT_EQ(refused(domain + on + url + keys + "proof_registry = \"" + contract + "\"\n"), "loaded");
  EXPECT_EQ(refused(domain + on + url + keys + "proof_registry = \"\"\n"), "loaded");
  EXPECT_EQ(refused(on), "chain.rpc_url");
  EXPECT_EQ(refused(domain + on + "rpc_url = \"https://node\"\n" + keys), "chain.rpc_url");
  EXPECT_EQ(refused(domain + on + url), "chain.keystore");
  EXPECT_EQ(refused(domain + on + url + "keystore = \"/k.json\"\n"), "chain.password_file");
  EXPECT_EQ(refused(on + url + keys), "chain.proof_registry") << "the development domain's zero contract";
  EXPECT_EQ(refused(domain + on + url + keys + "proof_registry = \"0x00000000000000000000000000000000000000bb\"\n"),
            "chain.proof_registry");
  EXPECT_EQ(refused("[chain]\nproof_registry = \"0x12\"\n"), "chain.proof_registry");
  EXPECT_EQ(refused("[chain]\nenabled = \"yes\"\n"), "chain.enabled");
  EXPECT_EQ(refused("[chain]\nrpc_ur = \"http://x:1\"\n"), "chain.rpc_ur");
  EXPECT_EQ(refused("[chain]\nkeystore = 5\n"), "chain.keystore");
  EXPECT_EQ(refused("[chain]\nanchor_interval_s = 0\n"), "chain.anchor_interval_s");
  EXPECT_EQ(refused("[chain]\nanchor_interval_s = 86401\n"), "chain.anchor_interval_s");
  EXPECT_EQ(refused("[chain]\nconfirmations = 0\n"), "chain.confirmations");
  EXPECT_EQ(refused("[chain]\nresend_after_s = -1\n"), "chain.resend_after_s");
  EXPECT_EQ(refused("[chain]\nrpc_timeout_ms = 0\n"), "chain.rpc_timeout_ms");
  // Disabled, the node and the key files are not needed; the environment reaches every field.
  EXPECT_EQ(refused("[chain]\nenabled = false\n"), "loaded");
  EXPECT_EQ(refused("", {{"HAN_CHAIN_ENABLED", "true"}}), "chain.rpc_url");
  EXPECT_EQ(refused("", {{"HAN_CHAIN_ANCHOR_INTERVAL_S", "0"}}), "chain.anchor_interval_s");
  auto env = parse_gateway_config(domain, {{"HAN_CHAIN_ENABLED", "true"}, {"HAN_CHAIN_RPC_URL", "http://127.0.0.1:1/x"},
                                           {"HAN_CHAIN_KEYSTORE", "/k.json"}, {"HAN_CHAIN_PASSWORD_FILE", "/k.pw"},
                                           {"HAN_CHAIN_ANCHOR_INTERVAL_S", "5"}});
  ASSERT_TRUE(env.ok()) << env.error().detail;
  EXPECT_TRUE(env->chain.enabled);
  EXPECT_EQ(env->chain.rpc_url, "http://127.0.0.1:1/x");
  EXPECT_EQ(env->chain.anchor_interval_s, 5u);

  // A co-signer never anchors: open_gateway refuses before it touches the data dir.
  auto c = parse_gateway_config(domain + on + url + keys, {}).value();
  auto refused_cosigner = open_gateway("/nonexistent/never-made", c, true);
  ASSERT_FALSE(refused_cosigner.ok());
  EXPECT_EQ(refused_cosigner.error().field, "chain.enabled");
}

// Review defect: the quality checks took +inf (the TOML reader refuses it, a config built in code did not):
// alpha = inf made N = NaN for an exact duplicate and diversity_gain = inf a NaN factor at diversity 0, which
// the registry refuses to store, after signing. Pipeline::create runs this check.
TEST(GatewayConfig, QualityFactorsMustBeFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::function<void(QualityConfig&)>, std::string>> cases = {
      {[&](QualityConfig& q) { q.novelty_alpha = inf; }, "quality.novelty_alpha"},
      {[&](QualityConfig& q) { q.diversity_gain = inf; }, "quality.diversity_gain"},
      {[&](QualityConfig& q) { q.default_task_weight = inf; }, "quality.default_task_weight"},
      {[&](QualityConfig& q) { q.task_weights["walk"] = inf; }, "quality.task_weights.walk"},
  };
  ASSERT_TRUE(check_gateway_config(test_config()).ok());
  for (const auto& [spoil, field] : cases) {
    GatewayConfig c = test_config();
    spoil(c.quality);
    const auto s = check_gateway_config(c);
    ASSERT_FALSE(s.ok()) << field;
    EXPECT_EQ(s.error().code, "config_invalid");
    EXPECT_EQ(s.error().field, field);
  }
}

TEST(GatewayConfig, QualityWeightsMustSumToOne) {
  EXPECT_EQ(refused("[quality]\nscore_weights = { V1 = 0.5, V2 = 0.4 }\n"), "quality.score_weights");
  EXPECT_EQ(refused("[quality]\nscore_weights = { V1 = 0.5, V2 = 0.5 }\n"), "loaded");
  EXPECT_EQ(refused("[quality]\nscore_weights = {}\n"), "quality.score_weights");
  EXPECT_EQ(refused("[quality]\nscore_weights = { V1 = 1.5, V2 = -0.5 }\n"), "quality.score_weights.V1");
  EXPECT_EQ(refused("[quality]\nlambda0 = 0.5\n"), "quality.lambda0");
  // A pipeline refuses such a config too, whoever built it.
  GatewayConfig c = test_config();
  c.quality.score_weights = {{"V1", 0.3}};
  TempDir dir;
  auto reg = registry::Registry::open(dir.file("r.db"), c.registry).value();
  auto p = Pipeline::create({c, std::move(reg), shared_gate(), OracleSigner::from_keys({}), {}});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().field, "quality.score_weights");
}

TEST(GatewayConfig, EnvironmentOverrides) {
  const std::string text = "[server]\nlisten = \"127.0.0.1:1\"\n";
  auto c = parse_gateway_config(text,
                                {{"HAN_SERVER_LISTEN", "0.0.0.0:9000"},
                                 {"HAN_LEDGER_BASE_CAPACITY", "7"},
                                 {"HAN_QUALITY_SCORE_WEIGHTS", "{ A = 0.25, B = 0.75 }"},
                                 {"HAN_DOMAIN_VERIFYING_CONTRACT", "0x00000000000000000000000000000000000000aa"},
                                 {"HAN_LEDGER_CREDIT_PRICE_WEI", "123456789012345678901234567890"},
                                 {"HAN_DEVELOPMENT", "false"},
                                 {"HAN_G1_REFERENCE", "/not/ours"},
                                 {"PATH", "/bin"}});
  ASSERT_TRUE(c.ok()) << c.error().detail;
  EXPECT_EQ(c->server.listen, "0.0.0.0:9000");
  EXPECT_EQ(c->registry.ledger.base_capacity, 7u);
  EXPECT_EQ(c->quality.score_weights.at("B"), 0.75);
  EXPECT_FALSE(c->development);
  EXPECT_EQ(c->registry.ledger.credit_price_wei, uint256("123456789012345678901234567890"));
  EXPECT_EQ(refused(text, {{"HAN_SERVER_LISTN", "x"}}), "server.listn");
  EXPECT_EQ(refused(text, {{"HAN_SERVER_IO_THREADS", "many"}}), "server.io_threads");
  EXPECT_EQ(refused(text, {{"HAN_LEDGER_BASE_CAPACITY", "-3"}}), "ledger.base_capacity");
}

// The per-address connection cap and the header deadline: defaults a client never meets, overridable
// (the tests' many loopback connections), refused at load when 0.
TEST(GatewayConfig, ConnectionCapPerAddressAndHeaderDeadline) {
  const std::string text = "[server]\nlisten = \"127.0.0.1:1\"\n";
  auto shipped = load_gateway_config(default_gateway_config_path());
  ASSERT_TRUE(shipped.ok()) << shipped.error().detail;
  EXPECT_EQ(shipped->server.max_connections_per_ip, 32u);
  EXPECT_EQ(shipped->server.header_timeout_ms, 5000u);
  EXPECT_LT(shipped->server.header_timeout_ms, shipped->server.read_timeout_ms);
  auto c = parse_gateway_config(text, {{"HAN_SERVER_MAX_CONNECTIONS_PER_IP", "500"}, {"HAN_SERVER_HEADER_TIMEOUT_MS", "250"}},
                                "test.toml");
  ASSERT_TRUE(c.ok()) << c.error().detail;
  EXPECT_EQ(c->server.max_connections_per_ip, 500u);
  EXPECT_EQ(c->server.header_timeout_ms, 250u);
  EXPECT_EQ(refused(text, {{"HAN_SERVER_MAX_CONNECTIONS_PER_IP", "0"}}), "server.max_connections_per_ip");
  EXPECT_EQ(refused("[server]\nheader_timeout_ms = 0\n"), "server.header_timeout_ms");
}

// The ledger config is pinned on first open: a gateway reopened with another price or TGE refuses.
TEST(GatewayConfig, LedgerConfigIsPinnedInTheDatabase) {
  TempDir dir;
  GatewayConfig c = test_config();
  ASSERT_TRUE(open_gateway(dir.path.string(), c).ok());
  GatewayConfig price = c;
  price.registry.ledger.credit_price_wei = 42;
  auto refused_price = open_gateway(dir.path.string(), price);
  ASSERT_FALSE(refused_price.ok());
  EXPECT_EQ(refused_price.error().code, "ledger_config_mismatch");
  EXPECT_EQ(refused_price.error().field, "ledger.credit_price_wei");
  GatewayConfig tge = c;
  tge.registry.ledger.tge_time += 86400;
  EXPECT_EQ(open_gateway(dir.path.string(), tge).error().field, "ledger.tge_time");
  EXPECT_TRUE(open_gateway(dir.path.string(), c).ok());
}

unsigned mode_of(const std::filesystem::path& p) {
  struct stat st {};
  ::lstat(p.c_str(), &st);
  return st.st_mode & 07777;
}

// First run: a private subfolder (0700) with the database, a development keystore and its password (0600);
// the given folder's own mode is never changed; later runs reuse the key.
TEST(OpenGateway, FirstRunCreatesPrivateStateAndNeverChmodsTheDataDir) {
  TempDir dir;
  ASSERT_EQ(::chmod(dir.path.c_str(), 01777), 0);  // like /tmp
  auto first = open_gateway(dir.path.string(), test_config());
  ASSERT_TRUE(first.ok()) << first.error().detail;
  EXPECT_EQ(mode_of(dir.path), 01777u);
  const GatewayPaths& p = first->paths;
  EXPECT_EQ(mode_of(p.private_dir), 0700u);
  EXPECT_EQ(mode_of(p.keystore), 0600u);
  EXPECT_EQ(mode_of(p.password), 0600u);
  EXPECT_TRUE(std::filesystem::exists(p.database));
  EXPECT_EQ(first->notes.size(), 2u);
  const std::string address = first->oracle_address;
  EXPECT_NE(first->notes[0].find(address), std::string::npos);
  const std::string password = han::test::slurp(p.password);
  for (const auto& note : first->notes) EXPECT_EQ(note.find(password.substr(0, 16)), std::string::npos);
  first = make_error("closed", "");

  auto second = open_gateway(dir.path.string(), test_config());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->oracle_address, address);
  EXPECT_TRUE(second->notes.empty());
}

TEST(OpenGateway, RefusesLooseKeyFilesAndForeignFolders) {
  TempDir dir;
  GatewayPaths p;
  {
    auto g = open_gateway(dir.path.string(), test_config());
    ASSERT_TRUE(g.ok());
    p = g->paths;
  }
  ASSERT_EQ(::chmod(p.password.c_str(), 0644), 0);
  auto loose = open_gateway(dir.path.string(), test_config());
  ASSERT_FALSE(loose.ok());
  EXPECT_EQ(loose.error().code, "key_file_mode");
  EXPECT_NE(loose.error().detail.find("chmod 600"), std::string::npos);
  ASSERT_EQ(::chmod(p.password.c_str(), 0600), 0);
  ASSERT_EQ(::chmod(p.keystore.c_str(), 0640), 0);
  EXPECT_EQ(open_gateway(dir.path.string(), test_config()).error().code, "key_file_mode");
  ASSERT_EQ(::chmod(p.keystore.c_str(), 0600), 0);
  // A keystore replaced by a symbolic link is not followed.
  std::filesystem::rename(p.keystore, p.keystore + ".real");
  std::filesystem::create_symlink(p.keystore + ".real", p.keystore);
  EXPECT_EQ(open_gateway(dir.path.string(), test_config()).error().code, "key_file_unreadable");
  std::filesystem::remove(p.keystore);
  std::filesystem::rename(p.keystore + ".real", p.keystore);
  // The private folder opened to others is refused, not repaired.
  ASSERT_EQ(::chmod(p.private_dir.c_str(), 0755), 0);
  EXPECT_EQ(open_gateway(dir.path.string(), test_config()).error().code, "data_dir_unusable");
  EXPECT_EQ(mode_of(p.private_dir), 0755u);
  // Outside development mode no key is made up.
  TempDir empty;
  GatewayConfig prod = test_config();
  prod.development = false;
  prod.registry.domain.verifying_contract = Address::parse("0x00000000000000000000000000000000000000aa").value();
  EXPECT_EQ(open_gateway(empty.path.string(), prod).error().code, "no_oracle_key");
}

}  // namespace
