// A co-signer far behind its leader catches up in pages (docs/chain.md "Quorum", docs/hardening.md G9):
// every request carries at most quorum.page_entries log entries, so no request outgrows the body limit.
// A page is stored only once proven a prefix of the leader's checkpoint tree (an RFC 6962 consistency
// proof from the co-signer's own root over its leaves and the page); nothing is signed before the
// checkpoint request, whose root the co-signer computes itself. A real leader pipeline (its CosignClient)
// talks to a real co-signer server on loopback; the leader's log is filled straight through its registry
// (no gate run), with a page of 8 entries and a 4 KiB body limit (about 50 entries in one body).
#include <poll.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <thread>

#include "cosign_client.h"
#include "han/chain/http_client.h"
#include "han/gateway/http/serve.h"
#include "han/registry/merkle.h"
#include "http/checkpoint_timer.h"
#include "loopback_listener.h"
#include "pipeline_fixture.h"

using namespace han;
using namespace han::gateway;
using namespace han::gateway::testing;

namespace {

constexpr std::uint64_t kPage = 8;
constexpr const char* kLeaderKey = "leader-ingest-key-0123456789abcdef";

GatewayConfig paged_config(std::uint64_t page_entries = kPage) {
  GatewayConfig c = test_config();
  c.quorum.page_entries = page_entries;
  return c;
}

// A co-signer answering what `answer` says over a raw socket, one connection at a time: bytes no real
// co-signer sends (wrong types, no JSON), as late as told.
class FakeCosigner {
 public:
  struct Reply {
    int status = 200;
    std::string body;
    std::chrono::milliseconds delay{0};
  };
  using Answerer = std::function<Reply(const std::string& target, const json& body)>;

  explicit FakeCosigner(Answerer answer) : answer_(std::move(answer)), fd_(test::listen_on_loopback(port_)) {
    thread_ = std::thread([this] { serve(); });
  }
  ~FakeCosigner() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  std::uint16_t port() const { return port_; }
  std::size_t largest_body() const { return largest_; }

 private:
  void serve() {
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) continue;
      answer_one(c);
      ::close(c);
    }
  }
  static std::size_t content_length(std::string head) {
    std::transform(head.begin(), head.end(), head.begin(), [](unsigned char ch) { return std::tolower(ch); });
    const auto at = head.find("content-length:");
    return at == std::string::npos ? 0 : std::stoull(head.substr(at + 15));
  }
  void answer_one(int c) {
    std::string in;
    std::size_t head_end = std::string::npos, want = 0;
    char buf[65536];
    while (head_end == std::string::npos || in.size() < want) {
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n <= 0) return;
      in.append(buf, static_cast<std::size_t>(n));
      if (head_end == std::string::npos && (head_end = in.find("\r\n\r\n")) != std::string::npos)
        want = head_end + 4 + content_length(in.substr(0, head_end));
    }
    largest_ = std::max<std::size_t>(largest_, want - head_end - 4);
    const std::string target = in.substr(in.find(' ') + 1, in.find(' ', in.find(' ') + 1) - in.find(' ') - 1);
    const Reply r = answer_(target, json::parse(in.substr(head_end + 4), nullptr, false));
    std::this_thread::sleep_for(r.delay);
    const std::string out = "HTTP/1.1 " + std::to_string(r.status) + " X\r\nContent-Length: " +
                            std::to_string(r.body.size()) + "\r\nConnection: close\r\n\r\n" + r.body;
    ::send(c, out.data(), out.size(), MSG_NOSIGNAL);
  }

  Answerer answer_;
  std::uint16_t port_ = 0;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> largest_{0};
  std::thread thread_;
};

struct CosignPaging : ::testing::Test {
  std::unique_ptr<PipelineHarness> leader = std::make_unique<PipelineHarness>(paged_config());
  std::unique_ptr<PipelineHarness> cosigner = std::make_unique<PipelineHarness>(paged_config(), true);
  std::unique_ptr<http::Server> server;
  std::uint16_t port = 0;
  unsigned rate_burst = 100;             // the co-signer's per-key bucket (ServerConfig's default)
  std::shared_ptr<CosignClient> client;  // the leader's, once lead() made it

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
    deps.config.rate_burst = rate_burst;
    deps.config.rate_per_s = rate_burst < 100 ? 0.01 : deps.config.rate_per_s;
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
  // The leader as a quorum leader, 2 of {leader, co-signer}, asking the co-signer's server (or `to`).
  void lead() { lead(port); }
  void lead(std::uint16_t to) {
    const std::string key_file = leader->dir.file("cosigner.key");
    std::ofstream(key_file) << kLeaderKey;
    ::chmod(key_file.c_str(), 0600);
    QuorumConfig& q = leader->config.quorum;
    q.m = 2;
    q.oracles = {leader->oracle.address(), key_from_seed("cosigner").address()};
    q.cosigners = {{"http://127.0.0.1:" + std::to_string(to), key_file}};
    auto made = CosignClient::create(q, leader->oracle.address());
    ASSERT_TRUE(made.ok()) << made.error().detail;
    client = *made;
    leader->pipeline = leader->make_pipeline(leader->signer, QuorumRole{client, ""});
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
  json page(std::uint64_t start, std::uint64_t count, std::uint64_t tree, std::uint64_t timestamp = kNow) const {
    const registry::Registry& reg = *leader->registry;
    const auto& domain = reg.config().domain;
    const eip712::LogCheckpoint cp{tree, reg.log_root(tree).value(), timestamp};
    json entries = json::array(), proof = json::array();
    for (const auto& e : reg.log_entries(start, count).value()) entries.push_back(e.hex());
    for (const auto& h : reg.consistency_proof(start + count, tree).value()) proof.push_back(h.hex());
    return {{"checkpoint", eip712::to_typed_data(cp, domain)}, {"digest", eip712::digest(cp, domain).hex()},
            {"start", start}, {"entries", entries}, {"consistency", proof}};
  }
  // `n` more leaves in the leader's log in one SQLite transaction (as log_store::append writes them, no
  // episodes behind them): a log past one log read (kMaxLogEntries) in a second, not minutes.
  void bulk_log(std::uint64_t n) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(leader->dir.file("r.db").c_str(), &db), SQLITE_OK);
    sqlite3_busy_timeout(db, 10000);
    std::vector<std::vector<Bytes32>> levels(64);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "SELECT level, hash FROM log_nodes ORDER BY level, idx", -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW) {
      Bytes32 h;
      std::memcpy(h.bytes.data(), sqlite3_column_blob(st, 1), 32);
      levels[static_cast<std::size_t>(sqlite3_column_int(st, 0))].push_back(h);
    }
    sqlite3_finalize(st);
    ASSERT_EQ(sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_stmt *leaf = nullptr, *node = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO log_leaves(idx, digest, leaf_hash) VALUES(?1, ?2, ?3)", -1, &leaf, nullptr);
    sqlite3_prepare_v2(db, "INSERT INTO log_nodes(level, idx, hash) VALUES(?1, ?2, ?3)", -1, &node, nullptr);
    const auto put_node = [&](unsigned level, std::uint64_t idx, const Bytes32& h) {
      sqlite3_bind_int(node, 1, static_cast<int>(level));
      sqlite3_bind_int64(node, 2, static_cast<sqlite3_int64>(idx));
      sqlite3_bind_blob(node, 3, h.bytes.data(), 32, SQLITE_TRANSIENT);
      EXPECT_EQ(sqlite3_step(node), SQLITE_DONE);
      sqlite3_reset(node);
      if (levels[level].size() == idx) levels[level].push_back(h);
    };
    for (std::uint64_t k = 0; k < n; ++k) {
      const std::uint64_t index = levels[0].size();
      const Bytes32 digest = keccak256("bulk-leaf-" + std::to_string(index));
      Bytes32 h = registry::merkle::leaf_hash(digest.view());
      sqlite3_bind_int64(leaf, 1, static_cast<sqlite3_int64>(index));
      sqlite3_bind_blob(leaf, 2, digest.bytes.data(), 32, SQLITE_TRANSIENT);
      sqlite3_bind_blob(leaf, 3, h.bytes.data(), 32, SQLITE_TRANSIENT);
      ASSERT_EQ(sqlite3_step(leaf), SQLITE_DONE);
      sqlite3_reset(leaf);
      put_node(0, index, h);
      unsigned level = 0;
      for (std::uint64_t i = index; i & 1; i >>= 1, ++level) {
        h = registry::merkle::node_hash(levels[level][i - 1], h);
        put_node(level + 1, i >> 1, h);
      }
    }
    sqlite3_finalize(leaf);
    sqlite3_finalize(node);
    ASSERT_EQ(sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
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

// The leader's one key carries every page of a catch-up (and every episode): a per-key bucket of 2 with
// no refill would refuse the third page (429) and the co-signer would never catch up.
TEST_F(CosignPaging, CosignRoutesAreNotRateLimitedPerKey) {
  rate_burst = 2;
  restart_cosigner();
  grow_log(100);
  lead();
  expect_cosigned(leader->pipeline->make_checkpoint(), 100);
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

// A co-signer's refusal is input: a malformed one (wrong types, no JSON) is that co-signer's refusal, never
// an exception (which left the checkpoint timer's thread and killed the leader), on the checkpoint's
// request, on a page and on an attestation.
TEST_F(CosignPaging, MalformedRefusalIsARefusalNotACrash) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"error":1})", ": HTTP 409"},
      {R"({"error":"x","differences":[5]})", ": x"},
      {R"({"error":"x","differences":[{"field":3,"leader":1}]})", ": x (: leader 1, co-signer null)"},
      {R"({"error":"entries_missing","holds":-1})", ": entries_missing"},
      {R"({"error":"too_many_entries","limit":"8"})", ": too_many_entries"},
      {R"({"error":"x","detail":[1]})", ": x"},
      {R"(["error"])", ": HTTP 409"},
      {"<html>bad gateway</html>", ": HTTP 409"}};
  grow_log(3);
  for (const std::uint64_t more : {std::uint64_t{0}, 2 * kPage}) {  // the checkpoint request; pages first
    grow_log(more);
    for (const auto& [body, says] : cases) {
      FakeCosigner fake([&body = body](const std::string&, const json&) { return FakeCosigner::Reply{409, body}; });
      lead(fake.port());
      Answer a;
      EXPECT_NO_THROW(a = leader->pipeline->make_checkpoint()) << body;
      EXPECT_EQ(a.status, 503) << body << " " << a.body.dump();
      EXPECT_EQ(a.body.value("error", ""), "quorum_not_met") << a.body.dump();
      EXPECT_NE(a.body.value("detail", "").find(says), std::string::npos) << body << " " << a.body.dump();
      const Bytes32 digest = keccak256(std::string_view("an attestation"));
      Collected c;
      EXPECT_NO_THROW(c = client->attestation(json::object(), json::object(), json::object(), digest, std::nullopt));
      ASSERT_EQ(c.refusals.size(), 1u) << body;
      EXPECT_NE(c.refusals.front().find(says), std::string::npos) << body << " " << c.refusals.front();
      EXPECT_EQ(client->complete(c, *leader->signer, digest).error().code, "quorum_not_met");
    }
  }
}

// A CSV episode without fps (read at 30, SPEC §4.1) goes to the co-signers with the rate it was read at: a
// co-signer of the previous version refused a motionCsv without fps, so a rolling upgrade lost its quorum.
TEST_F(CosignPaging, EpisodeWithoutFpsIsForwardedWithTheRateItWasReadAt) {
  std::mutex mu;
  json seen;
  FakeCosigner fake([&](const std::string& target, const json& body) {
    std::lock_guard l(mu);
    if (target == "/v1/cosign/attestation") seen = body;
    return FakeCosigner::Reply{503, R"({"error":"busy","detail":"d"})"};
  });
  lead(fake.port());
  json req = leader->request(walk_csv(61));
  req.erase("fps");
  const Answer a = leader->pipeline->submit_episode(req);
  EXPECT_EQ(a.status, 503) << a.body.dump().substr(0, 300);
  std::lock_guard l(mu);
  ASSERT_TRUE(seen.contains("episode")) << seen.dump().substr(0, 200);
  EXPECT_EQ(seen["episode"].value("fps", 0.0), 30.0);
  EXPECT_EQ(seen["episode"]["motionCsv"], req["motionCsv"]);
}

// A co-signer's answer nested 200 000 deep (400 KB) overflowed the leader's stack when it printed the
// difference (nlohmann dumps and copies recursively): the leader is down for every client. Now the answer
// does not read, and the refusal says only its status.
TEST_F(CosignPaging, DeeplyNestedRefusalDoesNotCrashTheLeader) {
  constexpr std::size_t kDepth = 200000;
  const std::string deep = std::string(kDepth, '[') + std::string(kDepth, ']');
  const std::string body =
      R"({"error":"attestation_differs","differences":[{"field":"band","leader":)" + deep + R"(,"cosigner":1}]})";
  grow_log(3);
  FakeCosigner fake([&body](const std::string&, const json&) { return FakeCosigner::Reply{409, body}; });
  lead(fake.port());
  const Answer a = leader->pipeline->make_checkpoint();
  EXPECT_EQ(a.body.value("error", ""), "quorum_not_met") << a.body.dump().substr(0, 300);
  EXPECT_NE(a.body.value("detail", "").find("HTTP 409"), std::string::npos) << a.body.dump().substr(0, 300);
}

// A co-signer's refusal is copied into the leader's 503 (and so to its clients and their logs): one of
// megabytes is cut to 200 bytes a string and 16 differences, never inside a UTF-8 character, with no
// control character left; before, the whole of it was copied.
TEST_F(CosignPaging, OversizedRefusalIsCappedInTheLeadersAnswer) {
  const std::string huge(1u << 20, 'x');
  std::string accents = "a";  // "é" is 2 bytes: byte 200 falls inside one
  for (int i = 0; i < 100000; ++i) accents += "\u00e9";
  json diffs = json::array();
  for (int i = 0; i < 2000; ++i)
    diffs.push_back({{"field", huge.substr(0, 1000)},
                     {"leader", huge.substr(0, 2000)},
                     {"cosigner", "\x1b[31m" + accents.substr(0, 999)}});
  const std::vector<json> cases = {
      {{"error", huge}, {"detail", "d"}},
      {{"error", "x"}, {"detail", accents}},
      {{"error", "x\x1b]0;title\x07"}, {"detail", "line\nbreak\x7f\u0085"}},
      {{"error", "attestation_differs"}, {"differences", diffs}}};
  constexpr std::size_t kBound = 16 * 1024;  // 16 differences of 3 strings of about 200 bytes, and the URL
  grow_log(3);
  for (const auto& refusal : cases) {
    const std::string body = refusal.dump();
    FakeCosigner fake([&body](const std::string&, const json&) { return FakeCosigner::Reply{409, body}; });
    lead(fake.port());
    const Answer a = leader->pipeline->make_checkpoint();
    EXPECT_EQ(a.body.value("error", ""), "quorum_not_met") << a.body.dump().substr(0, 300);
    EXPECT_NO_THROW((void)a.body.dump());  // the strict dump throws on invalid UTF-8
    const std::string detail = a.body.value("detail", "");
    EXPECT_LT(detail.size(), kBound) << body.substr(0, 100);
    EXPECT_EQ(std::count_if(detail.begin(), detail.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }), 0)
        << detail;
    EXPECT_EQ(detail.find("\u0085"), std::string::npos) << detail;
    const Bytes32 digest = keccak256(std::string_view("an attestation"));
    const Collected c = client->attestation(json::object(), json::object(), json::object(), digest, std::nullopt);
    ASSERT_EQ(c.refusals.size(), 1u);
    EXPECT_LT(c.refusals.front().size(), kBound);
    EXPECT_NO_THROW((void)json(c.refusals.front()).dump());
  }
  const auto detail_of = [&](const json& refusal) {
    FakeCosigner fake([body = refusal.dump()](const std::string&, const json&) {
      return FakeCosigner::Reply{409, body};
    });
    lead(fake.port());
    return leader->pipeline->make_checkpoint().body.value("detail", "");
  };
  const std::string many = detail_of(cases[3]);
  EXPECT_NE(many.find("(and 1984 more differences)"), std::string::npos) << many.substr(0, 300);
  EXPECT_NE(many.find(R"(co-signer "\u001b[31ma)"), std::string::npos) << many.substr(0, 300);  // escaped by the dump
  const std::string controls = detail_of(cases[2]);
  // C0, DEL and C1 controls as '?' (split: "??)" is a trigraph)
  EXPECT_NE(controls.find(": x?]0;title? (line?break?" "?)"), std::string::npos) << controls;
}

// The checkpoint timer's thread has no caller: an exception in signing is logged and the next tick tries
// again, instead of std::terminate.
TEST_F(CosignPaging, CheckpointTimerOutlivesAnExceptionInSigning) {
  grow_log(3);
  std::atomic<int> calls{0};
  http::CheckpointTimer timer(*leader->registry, [&calls]() -> Answer {
    ++calls;
    throw std::runtime_error("a bug in signing");
  }, 1);
  for (int i = 0; i < 200 && calls == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_GE(calls, 1);
  EXPECT_NO_THROW(timer.stop());  // one more tick, on this thread
  EXPECT_GE(calls, 2);
}

// Every request of a catch-up gets what is left of timeout_ms, the checkpoint request and each setback
// included. A co-signer answering each request just before timeout_ms, pages with progress and then
// entries_missing one leaf lower at every checkpoint request, took 2 pages + 4 setbacks ≈ 6 × timeout_ms.
TEST_F(CosignPaging, SlowCosignerWithSetbacksIsBoundedByTimeoutMs) {
  // 400 ms of slack for the first page under a sanitizer on a loaded CI machine; the old handling took
  // 2 pages + 4 setbacks × 600 ms = 3.6 s, above the 2.5-s bound.
  constexpr auto kTimeout = std::chrono::milliseconds(1000), kLate = std::chrono::milliseconds(600);
  grow_log(20);
  FakeCosigner fake([&](const std::string& target, const json& body) {
    const std::uint64_t start = body.value("start", std::uint64_t{0});
    if (target == "/v1/cosign/entries")
      return FakeCosigner::Reply{200, json{{"holds", start + kPage}, {"treeSize", 20}}.dump(), kLate};
    const json setback = {{"error", "entries_missing"}, {"detail", "lost"}, {"field", "start"}, {"holds", start - 1}};
    return FakeCosigner::Reply{409, setback.dump(), kLate};
  });
  leader->config.quorum.timeout_ms = static_cast<unsigned>(kTimeout.count());
  lead(fake.port());
  const auto began = std::chrono::steady_clock::now();
  const Answer a = leader->pipeline->make_checkpoint();
  const auto took = std::chrono::steady_clock::now() - began;
  EXPECT_EQ(a.body.value("error", ""), "quorum_not_met") << a.body.dump();
  EXPECT_NE(a.body.value("detail", "").find("catching up (holds 8 of 20 entries"), std::string::npos) << a.body.dump();
  EXPECT_LT(took, 5 * kTimeout / 2) << std::chrono::duration_cast<std::chrono::milliseconds>(took).count() << " ms";
}

// The previous version's fallback (404 on /v1/cosign/entries: the gap in the checkpoint request) carries
// one log read at most: a co-signer or proxy answering 404 must not make the leader build the whole log.
TEST_F(CosignPaging, FallbackForAPreviousVersionCosignerIsBoundedToOneLogRead) {
  std::atomic<std::size_t> whole_gap{0};
  FakeCosigner fake([&](const std::string& target, const json& body) {
    if (target == "/v1/cosign/checkpoint") {
      whole_gap = body.contains("entries") ? body["entries"].size() : 0;
      return FakeCosigner::Reply{409, R"({"error":"checkpoint_differs","detail":"d","field":"rootHash"})"};
    }
    return FakeCosigner::Reply{404, R"({"error":"not_found","detail":"no route","field":"path"})"};
  });
  leader->config.quorum.timeout_ms = 60000;
  grow_log(20);
  lead(fake.port());
  EXPECT_EQ(leader->pipeline->make_checkpoint().body.value("error", ""), "quorum_not_met");
  EXPECT_EQ(whole_gap, 20u);  // as before: the whole gap in one body
  whole_gap = 0;
  bulk_log(registry::kMaxLogEntries);
  const Answer a = leader->pipeline->make_checkpoint();
  EXPECT_EQ(a.body.value("error", ""), "quorum_not_met") << a.body.dump();
  EXPECT_NE(a.body.value("detail", "").find("upgrade it to catch up"), std::string::npos) << a.body.dump();
  EXPECT_EQ(whole_gap, 0u);
  EXPECT_LT(fake.largest_body(), 8192u);  // the one page asked before the 404
}

// A page past the co-signer's body limit (413 body_too_large, which says no limit) is halved until one
// fits: 64 entries (≈ 4.6 KB) against a 4 KiB body limit.
TEST_F(CosignPaging, PageBeyondTheCosignersBodyLimitIsHalvedUntilItFits) {
  server.reset();
  cosigner = std::make_unique<PipelineHarness>(paged_config(64), true);
  ASSERT_TRUE(cosigner->registry->add_api_key("leader", registry::Role::ingest, kLeaderKey, kNow).ok());
  serve_cosigner();
  leader->config.quorum.page_entries = 64;
  grow_log(200);
  lead();
  expect_cosigned(leader->pipeline->make_checkpoint(), 200);
  grow_log(100);  // the smaller page is kept: no 413 again
  expect_cosigned(leader->pipeline->make_checkpoint(), 300);
}

// A page that cannot fit the body limit (≈ 70 bytes an entry plus 8 KiB) is a config error, naming the field.
TEST(CosignPageConfig, PageThatCannotFitTheBodyLimitIsRefused) {
  GatewayConfig c = test_config();
  EXPECT_TRUE(check_gateway_config(c).ok());  // 4096 entries in 8 MiB
  c.quorum.page_entries = registry::kMaxLogEntries;
  EXPECT_TRUE(check_gateway_config(c).ok());
  c.server.max_body_bytes = 65536;  // (65536 − 8192) / 70 = 819 entries
  c.quorum.page_entries = 819;
  EXPECT_TRUE(check_gateway_config(c).ok());
  c.quorum.page_entries = 820;
  auto s = check_gateway_config(c);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().field, "quorum.page_entries");
  EXPECT_NE(s.error().detail.find("server.max_body_bytes (65536): at most 819"), std::string::npos) << s.error().detail;
  c.server.max_body_bytes = 4096;
  c.quorum.page_entries = 1;
  EXPECT_EQ(check_gateway_config(c).error().field, "quorum.page_entries");
}

// A page under a checkpoint whose timestamp is beyond quorum.max_skew_s is refused before anything is
// stored, as the checkpoint request is: a leader key cannot append leaves under a fabricated, undated tree.
TEST_F(CosignPaging, PageUnderACheckpointOutsideTheSkewIsRefusedAndNotStored) {
  grow_log(20);
  const std::uint64_t skew = cosigner->config.quorum.max_skew_s;
  for (const std::uint64_t t : {kNow - skew - 1, kNow + skew + 1, std::uint64_t{1}}) {
    expect_refused(cosigner->pipeline->cosign_entries(page(0, kPage, 20, t)), 409, "timestamp_skew", "timestamp");
  }
  EXPECT_EQ(held(), 0u);
  EXPECT_EQ(cosigner->pipeline->cosign_entries(page(0, kPage, 20, kNow - skew)).body.value("holds", 0u), kPage);
}

}  // namespace
