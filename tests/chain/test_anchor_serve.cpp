// Anchoring from `hanctl serve` ([chain], docs/chain.md "Anchoring from serve") on a real local EVM: a
// single-oracle gateway on its own ProofRegistry (quorum 1) anchors its checkpoints by itself
// (rootOf(size) = the served root) and a newer one after more episodes; killed with SIGKILL between send
// and receipt, the restart anchors exactly once; with the node down it still takes episodes and anchors
// once the node is back; a loose key file or a co-signer with [chain] refuses to start, naming the field.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "chain_suite.h"
#include "gateway_node.h"
#include "han/chain/proof_registry.h"
#include "han/eip712/keystore.h"
#include "tcp_proxy.h"

namespace han::test {
namespace {

using nlohmann::json;

struct Served {
  PrivateKey oracle = PrivateKey::generate(), sender = PrivateKey::generate();
  PrivateKey contributor = PrivateKey::generate(), device = PrivateKey::generate();
  Address contract;
  eip712::Domain domain;
  std::unique_ptr<GatewayNode> node;
  std::string ingest;
};

class AnchorServe : public ChainE2E {
 protected:
  void TearDown() override { set_automine(*g->rpc, true); }  // a failed crash test must not stall the others

  /// A gateway whose [chain] (from the environment) anchors every second on a ProofRegistry of its own
  /// key, through `rpc_url`; not started.
  std::unique_ptr<Served> gateway(const std::string& rpc_url) {
    auto s = std::make_unique<Served>();
    s->contract = deploy(*g->rpc, g->deployer, "ProofRegistry",
                         {abi::AbiValue::list({addr_v(s->oracle.address())}), uint_v(1)},
                         chain::constructor_inputs("ProofRegistry").value());
    fund(*g->rpc, s->sender.address());
    s->domain = {"Humanoid Network Oracle", "1", kChainId, s->contract};
    s->node = std::make_unique<GatewayNode>(s->oracle, false);
    write_private(s->node->file("sender.json"), eip712::encrypt_keystore(s->sender, "sender-pw", {1024, 8, 1}).dump());
    write_private(s->node->file("sender.pw"), "sender-pw");
    s->node->env = {{"HAN_DOMAIN_CHAIN_ID", std::to_string(kChainId)},
                    {"HAN_DOMAIN_VERIFYING_CONTRACT", s->contract.checksummed()},
                    {"HAN_SERVER_VALIDATOR_WORKERS", "1"},
                    {"HAN_SERVER_CHECKPOINT_INTERVAL_S", "1"},
                    {"HAN_CHAIN_ENABLED", "true"},
                    {"HAN_CHAIN_RPC_URL", rpc_url},
                    {"HAN_CHAIN_KEYSTORE", s->node->file("sender.json")},
                    {"HAN_CHAIN_PASSWORD_FILE", s->node->file("sender.pw")},
                    {"HAN_CHAIN_ANCHOR_INTERVAL_S", "1"},
                    {"HAN_CHAIN_CONFIRMATIONS", "1"},
                    {"HAN_CHAIN_RESEND_AFTER_S", "600"},  // no replacement while the crash test holds the block
                    {"HAN_CHAIN_RPC_TIMEOUT_MS", "3000"}};
    s->ingest = s->node->api_key("ingest");
    return s;
  }

  /// Starts it and binds the contributor's device.
  void start(Served& s) {
    s.node->start();
    const auto bound = call(*s.node, "POST", "/v1/devices", device_binding(s.device, s.contributor, s.domain), s.ingest);
    ASSERT_EQ(bound.status, 201) << bound.body;
  }

  static void accept(const Served& s, std::size_t frames) {
    const auto r = call(*s.node, "POST", "/v1/episodes",
                        signed_episode(frames, s.device, s.contributor.address(), s.domain), s.ingest);
    ASSERT_EQ(r.status, 201) << r.body;
  }

  /// The served checkpoint once the timer signed `size` (bounded wait): its root.
  static Bytes32 checkpoint_root(const Served& s, std::uint64_t size) {
    for (int i = 0; i < 300; ++i) {
      const json cp = call(*s.node, "GET", "/v1/log/checkpoint").json();
      if (cp.is_object() && cp.value("treeSize", std::uint64_t{0}) == size)
        return Bytes32::from_hex(cp["rootHash"].get<std::string>()).value();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "no checkpoint of size " << size;
    return {};
  }

  /// ProofRegistry.rootOf(size) once set, zero after `seconds`.
  static Bytes32 anchored(const Served& s, std::uint64_t size, int seconds = 60) {
    Bytes32 root;
    for (int i = 0; i < seconds * 10 && root.is_zero(); ++i) {
      if (i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      auto r = chain::anchored_root(*g->rpc, s.contract, size);
      if (r) root = *r;
    }
    return root;
  }

  static std::size_t anchor_events(const Served& s, std::uint64_t size) {
    std::size_t n = 0;
    for (const auto& a : chain::read_anchors(*g->rpc, s.contract).value()) n += a.tree_size == size;
    return n;
  }

  static std::optional<registry::Publication> publication(const Served& s, std::uint64_t size) {
    auto reg = registry::Registry::open_read_only(s.node->db());
    if (!reg) return std::nullopt;
    auto p = (*reg)->publication(size);
    return p ? *p : std::nullopt;
  }

  /// The publication once it has `status` (bounded wait), or as it last was.
  static std::optional<registry::Publication> wait_status(const Served& s, std::uint64_t size, PublicationStatus status) {
    auto p = publication(s, size);
    for (int i = 0; i < 300 && !(p && p->status == status); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      p = publication(s, size);
    }
    return p;
  }
};

TEST_F(AnchorServe, AnchorsItsCheckpointsByItselfAndANewerOneAfterMoreEpisodes) {
  auto s = gateway(g->node.url());
  start(*s);
  accept(*s, 60);
  const Bytes32 root1 = checkpoint_root(*s, 1);
  EXPECT_EQ(anchored(*s, 1), root1);
  accept(*s, 61);
  accept(*s, 62);
  const Bytes32 root3 = checkpoint_root(*s, 3);
  EXPECT_EQ(anchored(*s, 3), root3) << s->node->log();
  EXPECT_EQ(anchor_events(*s, 1), 1u);
  EXPECT_EQ(anchor_events(*s, 3), 1u);
  const auto p = wait_status(*s, 3, PublicationStatus::confirmed);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, PublicationStatus::confirmed);
  EXPECT_EQ(p->sender, s->sender.address());
  EXPECT_NE(s->node->log().find("\"msg\":\"anchor_published\""), std::string::npos) << s->node->log();
  EXPECT_EQ(s->node->stop(), 0);
}

TEST_F(AnchorServe, KilledBetweenSendAndReceiptAnchorsOnceAfterRestart) {
  auto s = gateway(g->node.url());
  start(*s);
  const auto nonce_before = g->rpc->transaction_count(s->sender.address(), "latest").value();
  set_automine(*g->rpc, false);  // the node holds the transaction unmined
  accept(*s, 60);
  std::optional<registry::Publication> pending;
  for (int i = 0; i < 600 && !pending; ++i) {
    auto p = publication(*s, 1);
    const auto in_pool = g->rpc->transaction_count(s->sender.address(), "pending").value();
    if (p && p->status == PublicationStatus::pending && in_pool > nonce_before) pending = p;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(pending) << "no pending publication within 60 s\n" << s->node->log();
  EXPECT_EQ(s->node->stop(SIGKILL), 128 + SIGKILL);
  ASSERT_EQ(pending->attempts.size(), 1u);
  set_automine(*g->rpc, true);
  mine(*g->rpc);  // mines what the node still holds: the killed gateway's transaction

  s->node->start();
  const auto reg = registry::Registry::open_read_only(s->node->db()).value();
  EXPECT_EQ(anchored(*s, 1), reg->checkpoint_at(1).value()->checkpoint.root_hash);
  wait_status(*s, 1, PublicationStatus::confirmed);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // a few more passes: none may publish again
  const auto found = publication(*s, 1);
  ASSERT_TRUE(found);
  const auto& done = *found;
  EXPECT_EQ(done.status, PublicationStatus::confirmed) << s->node->log();
  EXPECT_EQ(done.attempts.size(), 1u) << "the restart re-used the recorded transaction";
  EXPECT_EQ(done.tx_hash, pending->attempts[0].tx_hash);
  EXPECT_EQ(anchor_events(*s, 1), 1u) << "anchored exactly once";
  EXPECT_EQ(g->rpc->transaction_count(s->sender.address(), "latest").value(), nonce_before + 1)
      << "one transaction from the sender";
  EXPECT_NE(s->node->log().find("\"msg\":\"anchor_resumed\""), std::string::npos) << s->node->log();
}

TEST_F(AnchorServe, NodeDownStillTakesEpisodesAndAnchorsOnceTheNodeIsBack) {
  const auto port = static_cast<unsigned short>(std::stoi(g->node.url().substr(g->node.url().rfind(':') + 1)));
  TcpProxy proxy(port);
  ASSERT_TRUE(proxy.is_up());
  proxy.down();
  auto s = gateway(proxy.url());
  start(*s);
  accept(*s, 60);
  accept(*s, 61);
  const Bytes32 root2 = checkpoint_root(*s, 2);
  std::this_thread::sleep_for(std::chrono::seconds(3));  // three anchoring passes against a node that is down
  EXPECT_TRUE(chain::anchored_root(*g->rpc, s->contract, 2).value().is_zero());
  EXPECT_NE(s->node->log().find("rpc_unreachable"), std::string::npos) << s->node->log();
  proxy.up();
  ASSERT_TRUE(proxy.is_up());
  EXPECT_EQ(anchored(*s, 2), root2) << s->node->log();
  EXPECT_EQ(anchor_events(*s, 2), 1u);
  accept(*s, 62);  // and it goes on serving
  EXPECT_EQ(s->node->stop(), 0);
}

TEST_F(AnchorServe, LooseKeyFileOrACosignerWithChainRefusesToStartNamingTheField) {
  auto s = gateway(g->node.url());
  const std::string data = s->node->file("data");
  auto refused = [&](std::vector<std::string> extra, const std::map<std::string, std::string>& env) {
    std::vector<std::string> args = {"/usr/bin/timeout", "60", HAN_HANCTL, "serve", "--data-dir", data, "--listen",
                                     "127.0.0.1:0"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_env(args, env, s->node->file("refused.txt"));
  };
  auto env = s->node->env;
  ::chmod(s->node->file("sender.json").c_str(), 0644);
  auto [loose, out1] = refused({}, env);
  EXPECT_EQ(loose, 2) << out1;
  EXPECT_NE(out1.find("chain.keystore"), std::string::npos) << out1;
  EXPECT_NE(out1.find("key_file_mode"), std::string::npos) << out1;
  ::chmod(s->node->file("sender.json").c_str(), 0600);
  env["HAN_CHAIN_PASSWORD_FILE"] = s->node->file("missing.pw");
  auto [missing, out2] = refused({}, env);
  EXPECT_EQ(missing, 2) << out2;
  EXPECT_NE(out2.find("chain.password_file"), std::string::npos) << out2;
  auto [cosigner, out3] = refused({"--cosigner"}, s->node->env);
  EXPECT_EQ(cosigner, 2) << out3;
  EXPECT_NE(out3.find("chain.enabled: a co-signer never anchors"), std::string::npos) << out3;
  env = s->node->env;
  env["HAN_CHAIN_CONFIRMATIONS"] = "0";
  auto [zero, out4] = refused({}, env);
  EXPECT_EQ(zero, 2) << out4;
  EXPECT_NE(out4.find("chain.confirmations"), std::string::npos) << out4;
}

}  // namespace
}  // namespace han::test
