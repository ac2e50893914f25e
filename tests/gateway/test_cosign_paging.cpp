// A co-signer far behind its leader catches up in pages (docs/chain.md "Quorum", docs/hardening.md G9):
// every request carries at most quorum.page_entries log entries, so no request outgrows the body limit.
// A page is stored only once proven a prefix of the leader's checkpoint tree (an RFC 6962 consistency
// proof from the co-signer's own root over its leaves and the page); nothing is signed before the
// checkpoint request, whose root the co-signer computes itself. A real leader pipeline (its CosignClient)
// talks to a real co-signer server on loopback; the leader's log is filled straight through its registry
// (no gate run), with a page of 8 entries and a 4 KiB body limit (about 50 entries in one body).
#include <sys/stat.h>
#include <unistd.h>

#include "cosign_client.h"
#include "han/chain/http_client.h"
#include "han/gateway/http/serve.h"
#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

constexpr std::uint64_t kPage = 8;
constexpr const char* kLeaderKey = "leader-ingest-key-0123456789abcdef";

GatewayConfig paged_config() {
  GatewayConfig c = test_config();
  c.quorum.page_entries = kPage;
  return c;
}

struct CosignPaging : ::testing::Test {
  std::unique_ptr<PipelineHarness> leader = std::make_unique<PipelineHarness>(paged_config());
  std::unique_ptr<PipelineHarness> cosigner = std::make_unique<PipelineHarness>(paged_config(), true);
  std::unique_ptr<http::Server> server;
  std::uint16_t port = 0;

  void SetUp() override {
    ASSERT_TRUE(cosigner->registry->add_api_key("leader", registry::Role::ingest, kLeaderKey, kNow).ok());
    serve_cosigner();
  }
  void TearDown() override { server.reset(); }

  // The co-signer's server over its current pipeline, on the same port once one was chosen.
  void serve_cosigner() {
    http::ServerDeps deps;
    deps.config.listen = "127.0.0.1:" + std::to_string(port);
    deps.config.max_body_bytes = 4096;
    deps.config.validator_workers = 1;
    deps.registry = cosigner->registry.get();
    deps.episodes = http::episode_backend(*cosigner->pipeline);
    deps.clock = [] { return kNow; };
    server = http::Server::start(std::move(deps)).value();
    port = server->port();
  }
  // A kill of the co-signer: server and pipeline (its CosignLog) gone, then reopened from the files.
  void restart_cosigner(std::optional<std::uint64_t> keep_leaves = std::nullopt) {
    server.reset();
    cosigner->pipeline.reset();
    const std::string log = cosigner->dir.file("cosigned_log.bin");
    if (keep_leaves) {
      ASSERT_EQ(::truncate(log.c_str(), static_cast<off_t>(*keep_leaves * 32)), 0);
    }
    cosigner->pipeline = cosigner->make_pipeline(cosigner->signer, QuorumRole{nullptr, log});
    serve_cosigner();
  }
  // The leader as a quorum leader, 2 of {leader, co-signer}, asking the co-signer's server.
  void lead() {
    const std::string key_file = leader->dir.file("cosigner.key");
    std::ofstream(key_file) << kLeaderKey;
    ::chmod(key_file.c_str(), 0600);
    QuorumConfig& q = leader->config.quorum;
    q.m = 2;
    q.oracles = {leader->oracle.address(), key_from_seed("cosigner").address()};
    q.cosigners = {{"http://127.0.0.1:" + std::to_string(port), key_file}};
    auto client = CosignClient::create(q, leader->oracle.address());
    ASSERT_TRUE(client.ok()) << client.error().detail;
    leader->pipeline = leader->make_pipeline(leader->signer, QuorumRole{*client, ""});
  }
  // `n` more accepted episodes in the leader's log.
  void grow_log(std::uint64_t n) {
    registry::Registry& reg = *leader->registry;
    const std::uint64_t first = reg.log_size().value();
    for (std::uint64_t i = first; i < first + n; ++i) {
      registry::AcceptRequest r;
      auto& a = r.attestation;
      a.episode_hash = keccak256("paged-episode-" + std::to_string(i));
      a.contributor = leader->contributor.address();
      a.task_id = eip712::task_id("walk_forward");
      a.quality_bps = 8000;
      a.physics = eip712::PhysicsMetrics{true, 4000, 31500, 12000, 120, 40};
      a.band = 4;
      a.validator_id = keccak256(std::string_view("validator"));
      a.timestamp = kNow - 10;
      const Bytes32 d = eip712::digest(a, reg.config().domain);
      r.signatures = {sign_digest(leader->oracle, d)};
      r.meta.source = "lab";
      r.meta.task = "walk_forward";
      r.meta.embodiment = "humanoid";
      r.meta.robot_name = "unitree_g1";
      r.meta.num_frames = 61;
      r.meta.submission_sig = Bytes(65, 0x11);
      r.meta.device = leader->device.address();
      r.meta.captured_at = kNow - 60;
      r.metrics = {true, 4.0, 31.5, 1.2, 0.012, 0.004};
      r.quality = 0.8;
      r.weight = {1.0, 1.0, 0.75};
      ASSERT_TRUE(reg.reserve_signing(registry::SigningKind::attestation, a.episode_hash.view(), d, a.timestamp).ok());
      auto accepted = reg.accept_episode(r);
      ASSERT_TRUE(accepted.ok()) << accepted.error().detail;
    }
  }
  // The leaves the co-signer holds durably (its file, 32 bytes a leaf).
  std::uint64_t held() const {
    struct stat st {};
    return ::stat(cosigner->dir.file("cosigned_log.bin").c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) / 32 : 0;
  }
  // A page [start, start + count) of the leader's checkpoint of size `tree`, as the leader sends it.
  json page(std::uint64_t start, std::uint64_t count, std::uint64_t tree) const {
    const registry::Registry& reg = *leader->registry;
    const auto& domain = reg.config().domain;
    const eip712::LogCheckpoint cp{tree, reg.log_root(tree).value(), kNow};
    json entries = json::array(), proof = json::array();
    for (const auto& e : reg.log_entries(start, count).value()) entries.push_back(e.hex());
    for (const auto& h : reg.consistency_proof(start + count, tree).value()) proof.push_back(h.hex());
    return {{"checkpoint", eip712::to_typed_data(cp, domain)}, {"digest", eip712::digest(cp, domain).hex()},
            {"start", start}, {"entries", entries}, {"consistency", proof}};
  }
  static void expect_refused(const Answer& a, int status, const std::string& error, const std::string& field) {
    EXPECT_EQ(a.status, status) << a.body.dump();
    EXPECT_EQ(a.body.value("error", ""), error) << a.body.dump();
    EXPECT_EQ(a.body.value("field", "?"), field) << a.body.dump();
    EXPECT_TRUE(a.body.contains("detail"));
  }
  void expect_cosigned(const Answer& a, std::uint64_t tree) {
    ASSERT_EQ(a.status, 200) << a.body.dump();
    EXPECT_EQ(a.body["treeSize"], tree);
    EXPECT_EQ(a.body["signatures"].size(), 2u) << a.body.dump();
    EXPECT_EQ(held(), tree);
  }
};

TEST_F(CosignPaging, CosignerManyPagesBehindCatchesUpAndCosigns) {
  // 100 entries: 13 pages, about 7 KB in one body, more than the co-signer's 4 KiB body limit.
  grow_log(100);
  lead();
  expect_cosigned(leader->pipeline->make_checkpoint(), 100);
  // The next checkpoint goes on from where the co-signer is.
  grow_log(30);
  expect_cosigned(leader->pipeline->make_checkpoint(), 130);
}

TEST_F(CosignPaging, PageThatIsNotAPrefixOfTheLeadersTreeIsNotStored) {
  grow_log(40);
  json forged = page(0, kPage, 40);
  forged["entries"][3] = keccak256(std::string_view("not the leader's leaf")).hex();
  expect_refused(cosigner->pipeline->cosign_entries(forged), 409, "checkpoint_differs", "rootHash");
  json bad_proof = page(0, kPage, 40);
  bad_proof["consistency"][0] = keccak256(std::string_view("not a node of the tree")).hex();
  expect_refused(cosigner->pipeline->cosign_entries(bad_proof), 409, "checkpoint_differs", "rootHash");
  EXPECT_EQ(held(), 0u);
  // The genuine pages are stored; a checkpoint over another root is still refused and signs nothing.
  const auto made = cosigner->signer->signatures_made();
  EXPECT_EQ(cosigner->pipeline->cosign_entries(page(0, kPage, 40)).body.value("holds", 0u), kPage);
  json last = page(32, kPage, 40);
  last.erase("consistency");
  for (std::uint64_t at = kPage; at < 32; at += kPage)
    ASSERT_EQ(cosigner->pipeline->cosign_entries(page(at, kPage, 40)).status, 200);
  last["entries"][7] = keccak256(std::string_view("another last leaf")).hex();
  expect_refused(cosigner->pipeline->cosign_checkpoint(last), 409, "checkpoint_differs", "rootHash");
  EXPECT_EQ(held(), 32u);
  EXPECT_EQ(cosigner->signer->signatures_made(), made);
}

TEST_F(CosignPaging, KilledMidCatchUpLosesNothingAndResumes) {
  lead();
  grow_log(100);
  for (std::uint64_t at = 0; at < 3 * kPage; at += kPage)
    ASSERT_EQ(cosigner->pipeline->cosign_entries(page(at, kPage, 100)).status, 200);
  restart_cosigner();
  EXPECT_EQ(held(), 3 * kPage);
  // A page it holds already is answered with where it is (the leader goes on from there).
  EXPECT_EQ(cosigner->pipeline->cosign_entries(page(0, kPage, 100)).body.value("holds", 0u), 3 * kPage);
  expect_cosigned(leader->pipeline->make_checkpoint(), 100);
}

TEST_F(CosignPaging, LeaderGoesOnFromWhereTheCosignerSaysItIs) {
  lead();
  grow_log(100);
  expect_cosigned(leader->pipeline->make_checkpoint(), 100);
  // The co-signer lost its last 60 leaves (an old backup): the leader, which knows it at 100, is told 40.
  restart_cosigner(40);
  grow_log(30);
  expect_cosigned(leader->pipeline->make_checkpoint(), 130);
}

TEST_F(CosignPaging, PageBeyondTheLimitIsRefusedNamingTheField) {
  grow_log(20);
  Answer a = cosigner->pipeline->cosign_entries(page(0, kPage + 1, 20));
  expect_refused(a, 413, "too_many_entries", "entries");
  EXPECT_EQ(a.body.value("limit", 0u), kPage);
  json whole = page(0, 20, 20);
  whole.erase("consistency");
  expect_refused(cosigner->pipeline->cosign_checkpoint(whole), 413, "too_many_entries", "entries");
  json long_proof = page(0, kPage, 20);
  long_proof["consistency"] = json::array();
  for (int i = 0; i < 129; ++i) long_proof["consistency"].push_back(keccak256(std::string_view("x")).hex());
  expect_refused(cosigner->pipeline->cosign_entries(long_proof), 413, "too_many_entries", "consistency");
  expect_refused(cosigner->pipeline->cosign_entries(page(16, 0, 20)), 400, "invalid_field", "entries");
  EXPECT_EQ(held(), 0u);
  // Over HTTP: the leader's ingest key is needed, as for /v1/cosign/checkpoint.
  chain::HttpRequest req;
  req.method = "POST";
  req.target = "/v1/cosign/entries";
  req.body = page(0, kPage + 1, 20).dump();
  const auto url = chain::parse_http_url("http://127.0.0.1:" + std::to_string(port)).value();
  EXPECT_EQ(chain::http_request(url, req).value().status, 401);
  req.bearer = kLeaderKey;
  EXPECT_EQ(chain::http_request(url, req).value().status, 413);
  // The page size is validated like its neighbours.
  for (std::uint64_t bad : {std::uint64_t{0}, registry::kMaxLogEntries + 1}) {
    GatewayConfig c = test_config();
    c.quorum.page_entries = bad;
    EXPECT_EQ(check_gateway_config(c).error().field, "quorum.page_entries");
  }
}

}  // namespace
