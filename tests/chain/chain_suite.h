// The test suite's chain: one hardhat node, the contracts deployed once by a generated key, three oracle
// keys (quorum 2), and helpers to build registries with signed leaves and to count anchors.
#pragma once

#include <chrono>

#include "chain_fixture.h"
#include "han/chain/proof_registry.h"
#include "han/chain/publisher.h"
#include "registry_fixture.h"

namespace han::test {

using registry::PublicationStatus;
using registry::testing::make_request;
using registry::testing::TempDir;

constexpr std::uint64_t kChainId = 31337;

struct Chain {
  HardhatNode node;
  std::optional<chain::RpcClient> rpc;
  PrivateKey deployer = PrivateKey::generate();
  PrivateKey publisher = PrivateKey::generate();
  PrivateKey oracles[3] = {PrivateKey::generate(), PrivateKey::generate(), PrivateKey::generate()};
  PrivateKey outsider = PrivateKey::generate();
  Address proof_registry, token, vault, credits, sink;
};

inline Chain* g = nullptr;

class ChainE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (g) return;  // one chain for every suite of the process; the environment below stops it
    g = new Chain;
    ASSERT_FALSE(g->node.url().empty()) << "hardhat node did not start: " << g->node.error();
    g->rpc = chain::RpcClient::connect(g->node.url()).value();
    auto& rpc = *g->rpc;
    ASSERT_EQ(rpc.chain_id().value(), kChainId);
    fund(rpc, g->deployer.address());
    fund(rpc, g->publisher.address());
    std::vector<abi::AbiValue> oracle_list;
    for (auto& k : g->oracles) oracle_list.push_back(addr_v(k.address()));
    g->proof_registry = deploy(rpc, g->deployer, "ProofRegistry", {abi::AbiValue::list(oracle_list), uint_v(2)},
                               chain::constructor_inputs("ProofRegistry").value());
    g->token = deploy(rpc, g->deployer, "test/TestHanToken");
    g->vault = deploy(rpc, g->deployer, "VeHanVault", {addr_v(g->token)},
                      chain::constructor_inputs("VeHanVault").value());
    g->sink = PrivateKey::generate().address();
    std::vector<abi::AbiValue> bps, pools;
    const std::uint64_t shares[7] = {2000, 1000, 3000, 1500, 1000, 1000, 500};
    for (auto s : shares) bps.push_back(uint_v(s));
    for (int i = 0; i < 7; ++i) pools.push_back(addr_v(PrivateKey::generate().address()));
    g->credits = deploy(rpc, g->deployer, "MotionCreditManager",
                        {addr_v(g->token), uint_v(uint256("1000000000000000000")), abi::AbiValue::list(bps),
                         abi::AbiValue::list(pools), abi::AbiValue::boolean(true), addr_v(g->sink)},
                        chain::constructor_inputs("MotionCreditManager").value());
    ASSERT_FALSE(g->credits.is_zero());
  }
  void SetUp() override { ASSERT_TRUE(g && g->rpc) << "no chain"; }

  registry::RegistryConfig config(std::optional<Address> contract = std::nullopt) const {
    auto c = registry::testing::test_config();
    c.domain.chain_id = kChainId;
    c.domain.verifying_contract = contract.value_or(g->proof_registry);
    return c;
  }

  /// A registry with `leaves` accepted episodes (seeded by `seed`), signed 2-of-3, anchored to `contract`.
  std::unique_ptr<registry::Registry> registry_with(const TempDir& dir, int leaves, int seed = 0,
                                                    std::optional<Address> contract = std::nullopt,
                                                    const std::string& file = "reg.db") {
    auto reg = registry::Registry::open(dir.file(file), config(contract)).value();
    const auto contributor = PrivateKey::generate().address();
    for (int i = 0; i < leaves; ++i) {
      const auto domain = config(contract).domain;
      auto req = make_request(seed * 1000 + i, g->oracles[0], domain, contributor, registry::testing::kTge + 10);
      req.signatures.push_back(sign_digest(g->oracles[1], eip712::digest(req.attestation, domain)));
      EXPECT_TRUE(registry::testing::reserve_and_accept(*reg, req).ok());
    }
    return reg;
  }

  /// A second ProofRegistry with the same oracle set (tests that must see only their own anchors).
  Address deploy_proof_registry() {
    std::vector<abi::AbiValue> oracle_list;
    for (auto& k : g->oracles) oracle_list.push_back(addr_v(k.address()));
    return deploy(*g->rpc, g->deployer, "ProofRegistry", {abi::AbiValue::list(oracle_list), uint_v(2)},
                  chain::constructor_inputs("ProofRegistry").value());
  }

  registry::Signer quorum_signer(std::vector<int> which) {
    return [which](const Bytes32& d) -> Result<std::vector<Signature>> {
      std::vector<Signature> sigs;
      for (int i : which) sigs.push_back(sign_digest(g->oracles[i], d));
      return sigs;
    };
  }

  static std::uint64_t now() {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::seconds>(
                                          std::chrono::system_clock::now().time_since_epoch())
                                          .count());
  }

  std::size_t anchors_at(std::uint64_t tree_size) {
    std::size_t n = 0;
    const auto anchors = chain::read_anchors(*g->rpc, g->proof_registry).value();
    for (const auto& a : anchors) n += a.tree_size == tree_size;
    return n;
  }
};

/// Stops the node after the last suite.
struct ChainEnvironment : ::testing::Environment {
  void TearDown() override {
    delete g;
    g = nullptr;
  }
};
inline ::testing::Environment* const kChainEnvironment = ::testing::AddGlobalTestEnvironment(new ChainEnvironment);

}  // namespace han::test
