// The HTTP layer on a real socket, in-process, with a real registry: routing (404/405), errors as
// {error, detail, field}, roles, limits (413/431), slow clients, keep-alive, the ledger endpoints, the
// bounded queue (429/503 + Retry-After) and shutdown. The episode work is a controllable backend here
// (the pipeline's own tests and test_http_e2e cover the real one): these tests are about the transport.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>

#include "han/eip712/hash.h"
#include "han/eip712/oracle_types.h"
#include "session.h"  // AddressCounts
#include "core.h"  // gateway/src/http: Dispatcher::dispatch without a socket, as the fuzz target drives it
#include "han/gateway/http/server.h"
#include "http_client.h"

namespace han::gateway::http {
namespace {

using nlohmann::json;
using test::HttpClient;
using test::HttpReply;

constexpr const char* kIngest = "ingest-key-0123456789abcdef";
constexpr const char* kIngest2 = "ingest-key-second-0123456789";
constexpr const char* kIndexer = "indexer-key-0123456789abcdef";
constexpr const char* kAuditor = "auditor-key-0123456789abcdef";
constexpr const char* kAdmin = "admin-key-0123456789abcdef01";
constexpr std::uint64_t kNow = 1'800'000'000;

// A gate-like job the test can hold and release, to fill the pool on purpose.
struct Latch {
  std::mutex mu;
  std::condition_variable cv;
  bool open = false;
  int entered = 0;
  void wait() {
    std::unique_lock l(mu);
    ++entered;
    cv.notify_all();
    cv.wait(l, [this] { return open; });
  }
  void release() {
    std::lock_guard l(mu);
    open = true;
    cv.notify_all();
  }
  void wait_entered(int n) {
    std::unique_lock l(mu);
    cv.wait(l, [&] { return entered >= n; });
  }
};

class HttpServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("han_http_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    registry::RegistryConfig rc;
    rc.ledger.tge_time = kNow - 86400;
    rc.ledger.base_capacity = 10;
    rc.ledger.credit_price_wei = uint256("1000000000000000000");
    reg_ = std::shared_ptr<registry::Registry>(registry::Registry::open((dir_ / "r.db").string(), rc).value().release());
    ASSERT_TRUE(reg_->add_api_key("ingest", registry::Role::ingest, kIngest, kNow).ok());
    ASSERT_TRUE(reg_->add_api_key("ingest2", registry::Role::ingest, kIngest2, kNow).ok());
    ASSERT_TRUE(reg_->add_api_key("indexer", registry::Role::indexer, kIndexer, kNow).ok());
    ASSERT_TRUE(reg_->add_api_key("auditor", registry::Role::auditor, kAuditor, kNow).ok());
    config_.listen = "127.0.0.1:0";
    config_.read_timeout_ms = 400;
    config_.header_timeout_ms = 400;
    config_.max_body_bytes = 4096;
    config_.max_header_bytes = 2048;
    config_.validator_workers = 1;
    config_.queue_capacity = 1;
    config_.queue_per_key = 2;
  }
  void TearDown() override {
    server_.reset();
    reg_.reset();
    std::filesystem::remove_all(dir_);
  }

  void start(EpisodeBackend backend = {}) {
    ServerDeps deps;
    deps.config = config_;
    deps.registry = reg_.get();
    deps.episodes = std::move(backend);
    deps.oracle_address = "0x0000000000000000000000000000000000000001";
    deps.clock = [] { return kNow; };
    server_ = Server::start(std::move(deps)).value();
  }
  HttpClient client() { return HttpClient("127.0.0.1", server_->port()); }
  // GET /healthz on a new connection, again every 10 ms until 200 or 5 s: the status last answered.
  int healthz_within_5s() {
    int status = 0;
    for (int i = 0; i < 500 && status != 200; ++i) {
      status = client().get("/healthz").status;
      if (status != 200) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return status;
  }

  // A backend whose submissions wait on the latch, then answer 201 with the body's "n".
  EpisodeBackend held_backend() {
    EpisodeBackend b;
    b.submit_episode = [this](const json& req) {
      latch_.wait();
      return Answer{201, {{"n", req.value("n", -1)}}, {}};
    };
    return b;
  }

  static void expect_error(const HttpReply& r, int status, const std::string& error, const std::string& field) {
    EXPECT_EQ(r.status, status) << r.body;
    const json j = r.json();
    ASSERT_TRUE(j.is_object()) << r.body;
    EXPECT_EQ(j.value("error", ""), error) << r.body;
    EXPECT_EQ(j.value("field", "?"), field) << r.body;
    EXPECT_TRUE(j.contains("detail")) << r.body;
  }

  // Every byte the server sends for `bytes` until it closes: a raw read, so a body that should be absent
  // cannot hide behind a parser that knows a HEAD answer has none.
  // `from`: the client's source address (any 127.x.y.z is this host's loopback); `pause_after`: bytes of
  // `bytes` sent first, then a pause of `pause`, then the rest.
  std::string wire(const std::string& bytes, const char* from = nullptr, std::size_t pause_after = 0,
                   std::chrono::milliseconds pause = {}) {
    boost::asio::io_context ioc;
    boost::beast::tcp_stream s(ioc);
    if (from) {
      s.socket().open(boost::asio::ip::tcp::v4());
      s.socket().bind(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address(from), 0));
    }
    s.socket().connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server_->port()));
    if (pause_after > 0) {
      boost::asio::write(s.socket(), boost::asio::buffer(bytes.data(), pause_after));
      std::this_thread::sleep_for(pause);
    }
    boost::asio::write(s.socket(), boost::asio::buffer(bytes.data() + pause_after, bytes.size() - pause_after));
    std::string got;
    std::array<char, 4096> buf{};
    boost::beast::error_code ec;
    s.expires_after(std::chrono::seconds(20));
    while (!ec) got.append(buf.data(), s.read_some(boost::asio::buffer(buf), ec));
    return got;
  }

  std::filesystem::path dir_;
  std::shared_ptr<registry::Registry> reg_;
  ServerConfig config_;
  std::unique_ptr<Server> server_;
  Latch latch_;
};

TEST_F(HttpServerTest, UnknownPathIs404AndWrongMethodIs405) {
  start();
  auto c = client();
  expect_error(c.get("/v1/nothing"), 404, "not_found", "path");
  expect_error(c.request("DELETE", "/v1/log/checkpoint"), 405, "method_not_allowed", "method");
  const auto claims = c.get("/v1/claims");
  expect_error(claims, 405, "method_not_allowed", "method");
  EXPECT_EQ(claims.headers.at("Allow"), "POST");  // RFC 9110 §15.5.6
  EXPECT_EQ(c.request("DELETE", "/healthz").headers.at("Allow"), "GET, HEAD");
  EXPECT_EQ(c.get("/v1/nothing").headers.count("Allow"), 0u);
}

TEST_F(HttpServerTest, HealthzAndMetricsOnOneKeepAliveConnection) {
  start();
  auto c = client();
  auto h = c.get("/healthz");
  EXPECT_EQ(h.status, 200);
  EXPECT_EQ(h.json()["status"], "ok");
  EXPECT_TRUE(c.connected());  // keep-alive: the next request reuses the connection
  auto m = c.get("/metrics");
  EXPECT_EQ(m.status, 200);
  EXPECT_NE(m.headers["Content-Type"].find("text/plain"), std::string::npos);
  EXPECT_NE(m.body.find("han_http_requests_total{method=\"GET\",route=\"/healthz\",status=\"200\"} 1"), std::string::npos) << m.body;
  EXPECT_NE(m.body.find("han_log_size 0"), std::string::npos);
}

TEST_F(HttpServerTest, RolesByBearerKey) {
  start();
  auto c = client();
  const std::string lock = R"({"eventId":"e1","owner":"0x00000000000000000000000000000000000000b1","amount":"100","unlockTime":1900000000,"at":1800000000})";
  expect_error(c.post("/v1/vehan/locks", lock), 401, "unauthorized", "Authorization");
  expect_error(c.post("/v1/vehan/locks", lock, "not-a-key-at-all-000000"), 401, "unauthorized", "Authorization");
  expect_error(c.post("/v1/vehan/locks", lock, kIngest), 403, "forbidden", "Authorization");
  auto ok = c.post("/v1/vehan/locks", lock, kIndexer);
  EXPECT_EQ(ok.status, 200) << ok.body;
  // Ledger reads need a key of any role; the log and the validator are public.
  expect_error(c.get("/v1/vehan/0x00000000000000000000000000000000000000b1"), 401, "unauthorized", "Authorization");
  auto read = c.get("/v1/vehan/0x00000000000000000000000000000000000000b1", {{"Authorization", std::string("Bearer ") + kAuditor}});
  EXPECT_EQ(read.status, 200) << read.body;
  EXPECT_EQ(read.json()["amount"], "100");
  EXPECT_EQ(c.get("/v1/log/entries").status, 200);
}

TEST_F(HttpServerTest, BodyAndHeaderLimits) {
  start();
  auto c = client();
  expect_error(c.post("/v1/devices", std::string(5000, 'x'), kIngest), 413, "body_too_large", "body");
  auto c2 = client();
  expect_error(c2.request("GET", "/healthz", {}, {{"X-Padding", std::string(3000, 'a')}}), 431, "headers_too_large", "headers");
  auto c3 = client();
  expect_error(c3.raw("NOT HTTP AT ALL\r\n\r\n"), 400, "bad_request", "request");
}

// A body over the limit, still being sent when the 413 goes out: the client reads the 413. Before, the
// server closed with the body unread, the kernel reset the connection, and the client got EPIPE or
// ECONNRESET instead of the answer (node_http_bad_input_e2e failed so under load).
TEST_F(HttpServerTest, BodyTooLargeAnswerReachesAClientStillSending) {
  config_.read_timeout_ms = 2000;
  start();
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket s(ioc);
  s.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server_->port()));
  const std::string body(200000, 'x');
  const std::string head = "POST /v1/devices HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                           "Authorization: Bearer " + std::string(kIngest) + "\r\nContent-Length: " +
                           std::to_string(body.size()) + "\r\n\r\n";
  boost::system::error_code ec;
  boost::asio::write(s, boost::asio::buffer(head + body.substr(0, 8192)), ec);
  ASSERT_FALSE(ec) << ec.message();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the 413 is sent meanwhile
  for (std::size_t at = 8192; at < body.size() && !ec; at += 8192)
    boost::asio::write(s, boost::asio::buffer(body.data() + at, std::min<std::size_t>(8192, body.size() - at)), ec);
  EXPECT_FALSE(ec) << "the body could not be sent: " << ec.message();
  s.shutdown(boost::asio::ip::tcp::socket::shutdown_send, ec);
  std::string got;
  std::array<char, 4096> buf{};
  ec = {};
  while (!ec) got.append(buf.data(), s.read_some(boost::asio::buffer(buf), ec));
  EXPECT_EQ(ec, boost::asio::error::eof) << ec.message();
  EXPECT_EQ(got.rfind("HTTP/1.1 413 ", 0), 0u) << got;
  EXPECT_NE(got.find("body_too_large"), std::string::npos) << got;
}

// The per-address connection cap counts a client: an IPv6 /64 (one host holds a whole /64: 256 source
// addresses took every slot) and an IPv4 address however it arrives (IPv4-mapped on a dual-stack socket).
TEST(AddressCounts, AnIpv6Slash64AndAMappedIpv4AddressAreOneClient) {
  namespace ip = boost::asio::ip;
  AddressCounts counts;
  ASSERT_TRUE(counts.try_add(ip::make_address("2001:db8:1:2::1"), 2));
  ASSERT_TRUE(counts.try_add(ip::make_address("2001:db8:1:2:ffff::9"), 2));
  EXPECT_FALSE(counts.try_add(ip::make_address("2001:db8:1:2:abcd:1:2:3"), 2)) << "the same /64";
  EXPECT_TRUE(counts.try_add(ip::make_address("2001:db8:1:3::1"), 2)) << "the next /64 is another client";
  ASSERT_TRUE(counts.try_add(ip::make_address("192.0.2.7"), 1));
  EXPECT_FALSE(counts.try_add(ip::make_address("::ffff:192.0.2.7"), 1)) << "mapped: the same IPv4 client";
  counts.remove(ip::make_address("::ffff:192.0.2.7"));
  EXPECT_TRUE(counts.try_add(ip::make_address("192.0.2.7"), 1)) << "released under either form";
  counts.remove(ip::make_address("2001:db8:1:2::5"));
  EXPECT_TRUE(counts.try_add(ip::make_address("2001:db8:1:2::6"), 2));
}

TEST_F(HttpServerTest, KeyIsCheckedBeforeTheBodyIsRead) {
  config_.max_body_bytes = 8u << 20;
  start();
  // Headers announcing ~8 MB and no body at all: the answer comes without waiting for it (before the
  // header was checked first, the server waited for the body until the read deadline, then closed).
  const std::string head = "POST /v1/devices HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                           "Content-Length: 8000000\r\n";
  const HttpReply none = client().raw(head + "\r\n");
  expect_error(none, 401, "unauthorized", "Authorization");
  EXPECT_FALSE(none.keep_alive);  // the unread body would be taken for the next request
  expect_error(client().raw(head + "Authorization: Bearer not-a-key-at-all-000000\r\n\r\n"), 401, "unauthorized",
               "Authorization");
  expect_error(client().raw(head + "Authorization: Bearer " + kIndexer + "\r\n\r\n"), 403, "forbidden", "Authorization");
  expect_error(client().raw("POST /v1/nothing HTTP/1.1\r\nHost: x\r\nContent-Length: 8000000\r\n\r\n"), 404,
               "not_found", "path");
  expect_error(client().raw("PUT /v1/devices HTTP/1.1\r\nHost: x\r\nContent-Length: 8000000\r\n\r\n"), 405,
               "method_not_allowed", "method");
  // A refusal of a request without a body keeps the connection; an admitted request still gets its body.
  auto c = client();
  expect_error(c.get("/v1/vehan/0x00000000000000000000000000000000000000b1"), 401, "unauthorized", "Authorization");
  EXPECT_TRUE(c.connected());
  expect_error(c.post("/v1/devices", "{}", kIngest), 400, "missing_field", "typedData");
}

TEST_F(HttpServerTest, ConnectionsBeyondTheCapAreRefused) {
  config_.max_connections = 2;
  start();
  auto a = client(), b = client();
  ASSERT_EQ(a.get("/healthz").status, 200);  // both held open (keep-alive)
  ASSERT_EQ(b.get("/healthz").status, 200);
  // The third is answered 503 at once, without the server reading a request (none is sent).
  const HttpReply over = client().raw("");
  expect_error(over, 503, "too_many_connections", "");
  EXPECT_EQ(over.headers.at("Retry-After"), "1");
  EXPECT_FALSE(over.keep_alive);
  // The two held connections are still served.
  EXPECT_EQ(a.get("/healthz").status, 200);
  EXPECT_EQ(b.get("/healthz").status, 200);
  EXPECT_NE(a.get("/metrics").body.find("han_overload_refusals_total{reason=\"too_many_connections\"} 1"),
            std::string::npos);
  // One closed: a new connection is served once the server has seen it close.
  a.close();
  EXPECT_EQ(healthz_within_5s(), 200);
}

TEST_F(HttpServerTest, OneAddressCannotTakeEveryConnection) {
  config_.max_connections = 8;
  config_.max_connections_per_ip = 3;
  start();
  std::deque<HttpClient> held;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(held.emplace_back("127.0.0.1", server_->port()).get("/healthz").status, 200);
  // A fourth from the same address is answered 429 at once (nothing read), though the server has room.
  const HttpReply over = client().raw("");
  expect_error(over, 429, "too_many_connections_per_ip", "");
  EXPECT_EQ(over.headers.at("Retry-After"), "1");
  EXPECT_FALSE(over.keep_alive);
  // Another client address is served meanwhile, and so are the held connections.
  EXPECT_EQ(wire("GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", "127.0.0.2").substr(0, 12), "HTTP/1.1 200");
  EXPECT_NE(held[0].get("/metrics").body.find("han_overload_refusals_total{reason=\"too_many_connections_per_ip\"} 1"),
            std::string::npos);
  // One closed: the address gets a connection again once the server has seen it close.
  held.pop_back();
  EXPECT_EQ(healthz_within_5s(), 200);
}

TEST_F(HttpServerTest, TheHeaderHasAShorterDeadlineThanTheBody) {
  config_.read_timeout_ms = 4000;
  config_.header_timeout_ms = 300;
  start();
  // A connection that sends nothing is closed, unanswered, at the header deadline (not the read deadline).
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(wire(""), "");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(2000));
  // So is one that sends half a header.
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(wire("GET /healthz HTTP/1.1\r\nHost: x\r\n"), "");
  EXPECT_LT(std::chrono::steady_clock::now() - t1, std::chrono::milliseconds(2000));
  // A body arriving after the header deadline, within the read deadline, is read and answered.
  const std::string head = "POST /v1/claims HTTP/1.1\r\nHost: x\r\nConnection: close\r\nContent-Length: 2\r\n\r\n";
  const std::string got = wire(head + "{}", nullptr, head.size(), std::chrono::milliseconds(700));
  EXPECT_EQ(got.substr(0, 12), "HTTP/1.1 403") << got;
  EXPECT_NE(got.find("claims_disabled"), std::string::npos) << got;
}

TEST_F(HttpServerTest, BearerSchemeIsCaseInsensitive) {
  start();
  const std::string at = "/v1/vehan/0x00000000000000000000000000000000000000b1";
  for (const std::string& scheme : std::initializer_list<std::string>{"Bearer ", "bearer ", "BEARER ", "bEaReR  "}) {
    EXPECT_EQ(client().get(at, {{"Authorization", scheme + kAuditor}}).status, 200) << scheme;
  }
  for (const std::string& bad : std::initializer_list<std::string>{std::string("Bearer") + kAuditor, std::string("Basic ") + kAuditor,
                                std::string("Bearer "), std::string("bearer wrong-key-0123456789abcdef"),
                                std::string("Bearer\t") + kAuditor}) {
    expect_error(client().get(at, {{"Authorization", bad}}), 401, "unauthorized", "Authorization");
  }
}

TEST_F(HttpServerTest, PostBodiesRefuseUnknownFields) {
  start();
  auto c = client();
  const std::string owner = "0x00000000000000000000000000000000000000b1";
  auto with = [](json j, const std::string& key, json v) {
    j[key] = std::move(v);
    return j;
  };
  const json lock = {{"eventId", "l1"}, {"owner", owner}, {"amount", "1000"}, {"unlockTime", kNow + 86400 * 30}, {"at", kNow}};
  expect_error(c.post("/v1/vehan/locks", with(lock, "bogus", 1).dump(), kIndexer), 400, "unknown_field", "bogus");
  expect_error(c.post("/v1/vehan/locks", with(lock, "unlocktime", 1).dump(), kIndexer), 400, "unknown_field", "unlocktime");
  ASSERT_EQ(c.post("/v1/vehan/locks", lock.dump(), kIndexer).status, 200);
  // Each operation takes its own fields: another operation's is unknown to it.
  const json base = {{"eventId", "l2"}, {"owner", owner}, {"at", kNow + 1}};
  expect_error(c.post("/v1/vehan/locks/increase", with(with(base, "amount", "1"), "unlockTime", kNow + 90 * 86400).dump(), kIndexer),
               400, "unknown_field", "unlockTime");
  expect_error(c.post("/v1/vehan/locks/extend", with(with(base, "unlockTime", kNow + 90 * 86400), "amount", "1").dump(), kIndexer),
               400, "unknown_field", "amount");
  expect_error(c.post("/v1/vehan/locks/withdraw", with(base, "amount", "1").dump(), kIndexer), 400, "unknown_field", "amount");
  const json purchase = {{"eventId", "p1"}, {"buyer", owner}, {"hanAmount", "1000000000000000000"}, {"at", kNow}};
  expect_error(c.post("/v1/credits/purchases", with(purchase, "note", "x").dump(), kIndexer), 400, "unknown_field", "note");
  expect_error(c.post("/v1/devices", json{{"typedData", json::object()}, {"signature", "0x"}, {"extra", 1}}.dump(), kIngest),
               400, "unknown_field", "extra");
  EXPECT_EQ(to_decimal(reg_->ve_lock(Address::parse(owner).value()).value().amount), "1000");  // nothing refused applied
}

TEST_F(HttpServerTest, LedgerEventIdsAreBoundedLikeEpisodeText) {
  config_.max_body_bytes = 1u << 20;
  start();
  auto c = client();
  const std::string owner = "0x00000000000000000000000000000000000000b1";
  auto lock = [&](const std::string& id) {
    return json{{"eventId", id}, {"owner", owner}, {"amount", "1000"}, {"unlockTime", kNow + 86400 * 30}, {"at", kNow}}.dump();
  };
  auto purchase = [&](const std::string& id) {
    return json{{"eventId", id}, {"buyer", owner}, {"hanAmount", "1000000000000000000"}, {"at", kNow}}.dump();
  };
  expect_error(c.post("/v1/vehan/locks", lock(std::string(100000, 'e')), kIndexer), 400, "invalid_field", "eventId");
  expect_error(c.post("/v1/vehan/locks", lock(std::string(257, 'e')), kIndexer), 400, "invalid_field", "eventId");
  expect_error(c.post("/v1/vehan/locks", lock("tx\n1"), kIndexer), 400, "invalid_field", "eventId");
  expect_error(c.post("/v1/vehan/locks", lock(""), kIndexer), 400, "invalid_field", "eventId");
  expect_error(c.post("/v1/credits/purchases", purchase(std::string(100000, 'p')), kIndexer), 400, "invalid_field", "eventId");
  EXPECT_EQ(c.post("/v1/vehan/locks", lock(std::string(256, 'e')), kIndexer).status, 200);  // the cap itself is allowed
  EXPECT_EQ(c.post("/v1/credits/purchases", purchase(std::string(256, 'p')), kIndexer).status, 201);
}

TEST_F(HttpServerTest, RefusalsNameTheRequestsField) {
  start();
  auto c = client();
  const std::string owner = "0x00000000000000000000000000000000000000b1";
  auto lock = [&](const char* path, const std::string& id, std::uint64_t unlock) {
    return c.post(path, json{{"eventId", id}, {"owner", owner}, {"amount", "1000"}, {"unlockTime", unlock}, {"at", kNow}}.dump(), kIndexer);
  };
  expect_error(lock("/v1/vehan/locks", "a", kNow - 1), 400, "unlock_in_past", "unlockTime");
  expect_error(lock("/v1/vehan/locks", "b", kNow + 10 * 365 * 86400), 400, "unlock_too_far", "unlockTime");
  ASSERT_EQ(lock("/v1/vehan/locks", "c", kNow + 86400 * 30).status, 200);
  expect_error(c.post("/v1/vehan/locks/extend", json{{"eventId", "d"}, {"owner", owner}, {"unlockTime", kNow + 86400}, {"at", kNow}}.dump(), kIndexer),
               409, "unlock_not_later", "unlockTime");
  expect_error(lock("/v1/vehan/locks", "c", kNow + 86400 * 31), 409, "event_id_conflict", "eventId");
  auto purchase = [&](const std::string& id, const char* amount) {
    return c.post("/v1/credits/purchases", json{{"eventId", id}, {"buyer", owner}, {"hanAmount", amount}, {"at", kNow}}.dump(), kIndexer);
  };
  expect_error(purchase("p0", "0"), 400, "zero_amount", "hanAmount");
  expect_error(purchase("p1", "1500000000000000000"), 400, "not_whole_credits", "hanAmount");
  ASSERT_EQ(purchase("p2", "1000000000000000000").status, 201);
  expect_error(purchase("p2", "2000000000000000000"), 409, "event_id_conflict", "eventId");
  // The log: `to` beyond the log is the parameter `to` (the registry checks it as a tree size).
  expect_error(c.get("/v1/log/proof/consistency?from=1&to=99"), 400, "size_out_of_range", "to");
  expect_error(c.get("/v1/log/proof/inclusion?index=0&size=99"), 400, "size_out_of_range", "size");
}

TEST_F(HttpServerTest, CustomMethodsShareOneMetricsSeries) {
  start();
  constexpr int kMethods = 40;
  for (int i = 0; i < kMethods; ++i) {
    const HttpReply r = client().raw("XMETHOD" + std::to_string(i) + " /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
    ASSERT_EQ(r.status, 405) << r.body;
  }
  const std::string m = client().get("/metrics").body;
  std::size_t series = 0;
  for (std::size_t at = m.find("\nhan_http_requests_total{"); at != std::string::npos;
       at = m.find("\nhan_http_requests_total{", at + 1)) {
    ++series;
  }
  EXPECT_LE(series, 3u) << m;  // GET /healthz 200 and the one "other" series (none per method)
  EXPECT_NE(m.find("han_http_requests_total{method=\"other\",route=\"unmatched\",status=\"405\"} " +
                   std::to_string(kMethods)), std::string::npos) << m;
  EXPECT_EQ(m.find("XMETHOD"), std::string::npos);
}

TEST_F(HttpServerTest, SlowClientIsDropped) {
  start();
  auto c = client();
  // Half a request line, then silence: the read deadline (400 ms here) closes the connection.
  const HttpReply r = c.raw("GET /healthz HTTP/1.1\r\nHost: x\r\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(client().get("/healthz").status, 200);  // and the server still answers others
}

TEST_F(HttpServerTest, MalformedQueriesAndEmptyLog) {
  start();
  auto c = client();
  expect_error(c.get("/v1/log/proof/inclusion"), 400, "missing_field", "index");
  expect_error(c.get("/v1/log/proof/inclusion?index=abc"), 400, "invalid_field", "index");
  expect_error(c.get("/v1/log/proof/inclusion?index=0"), 400, "index_out_of_range", "index");
  expect_error(c.get("/v1/log/proof/consistency?from=0&to=0"), 400, "invalid_sizes", "from");
  expect_error(c.get("/v1/log/entries?count=100000"), 400, "invalid_field", "count");
  auto e = c.get("/v1/log/entries");
  EXPECT_EQ(e.json()["treeSize"], 0);
  EXPECT_TRUE(e.json()["entries"].empty());
  expect_error(c.get("/v1/attestations/0x00"), 503, "not_ready", "");
}

TEST_F(HttpServerTest, DeviceBindingSignedByTheContributor) {
  start();
  auto c = client();
  const PrivateKey contributor = PrivateKey::from_bytes(keccak256(std::string_view("contributor")).view()).value();
  const PrivateKey other = PrivateKey::from_bytes(keccak256(std::string_view("other")).view()).value();
  const PrivateKey device = PrivateKey::from_bytes(keccak256(std::string_view("device")).view()).value();
  eip712::DeviceBinding b{device.address(), contributor.address(), kNow};
  const auto domain = reg_->config().domain;
  auto body = [&](const eip712::DeviceBinding& x, const PrivateKey& signer) {
    return json{{"typedData", eip712::to_typed_data(x, domain)},
                {"signature", sign_digest(signer, eip712::digest(x, domain)).hex()}}.dump();
  };
  expect_error(c.post("/v1/devices", body(b, other), kIngest), 401, "invalid_binding_signature", "signature");
  auto first = c.post("/v1/devices", body(b, contributor), kIngest);
  EXPECT_EQ(first.status, 201) << first.body;
  EXPECT_EQ(first.json()["device"], device.address().checksummed());
  EXPECT_EQ(c.post("/v1/devices", body(b, contributor), kIngest).status, 200);  // the same binding, retried
  eip712::DeviceBinding rebind{device.address(), other.address(), kNow};
  expect_error(c.post("/v1/devices", body(rebind, other), kIngest), 409, "device_already_bound", "typedData.message.device");
  json wrong_domain = json::parse(body(b, contributor));
  wrong_domain["typedData"]["domain"]["chainId"] = 1;
  expect_error(c.post("/v1/devices", wrong_domain.dump(), kIngest), 400, "domain_mismatch", "typedData.domain.chainId");
  EXPECT_EQ(*reg_->device_contributor(device.address()), contributor.address());
}

TEST_F(HttpServerTest, CreditsEligibilityAndClaims) {
  start();
  auto c = client();
  const std::string buyer = "0x00000000000000000000000000000000000000c1";
  const std::string purchase = json{{"eventId", "tx1:0"}, {"buyer", buyer}, {"hanAmount", "3000000000000000000"}, {"at", kNow}}.dump();
  auto p = c.post("/v1/credits/purchases", purchase, kIndexer);
  EXPECT_EQ(p.status, 201) << p.body;
  EXPECT_EQ(p.json()["credits"], 3);
  auto replay = c.post("/v1/credits/purchases", purchase, kIndexer);
  EXPECT_EQ(replay.status, 200);
  EXPECT_TRUE(replay.json()["replay"].get<bool>());
  expect_error(c.post("/v1/credits/purchases", json{{"eventId", "tx2:0"}, {"buyer", buyer}, {"hanAmount", 5}, {"at", kNow}}.dump(), kIndexer),
               400, "invalid_field", "hanAmount");
  const std::map<std::string, std::string> auth{{"Authorization", std::string("Bearer ") + kAuditor}};
  auto cr = c.get("/v1/credits/" + buyer, auth);
  EXPECT_EQ(cr.status, 200) << cr.body;
  EXPECT_EQ(cr.json()["credits"], 3);
  EXPECT_EQ(cr.json()["baseCapacity"], 10);
  auto el = c.get("/v1/eligibility/" + buyer, auth);
  EXPECT_EQ(el.status, 200);
  EXPECT_FALSE(el.json()["claimable"].get<bool>());
  expect_error(c.get("/v1/eligibility/0x12", auth), 400, "invalid_address", "address");
  expect_error(c.post("/v1/claims", json{{"contributor", buyer}}.dump(), kIngest), 403, "claims_disabled", "");
  expect_error(c.post("/v1/claims", "{}"), 403, "claims_disabled", "");
}

TEST_F(HttpServerTest, BoundedQueueAnswers429And503WithRetryAfter) {
  start(held_backend());
  // One worker, one waiting slot, two jobs per key.
  auto run = [this](const char* key, int n) {
    return std::async(std::launch::async, [this, key, n] { return client().post("/v1/episodes", json{{"n", n}}.dump(), key); });
  };
  auto a = run(kIngest, 1);
  latch_.wait_entered(1);  // job 1 runs
  auto b = run(kIngest, 2);
  while (client().get("/metrics").body.find("han_validation_queue_depth 1") == std::string::npos) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // job 2 waits
  }
  const HttpReply key_full = client().post("/v1/episodes", json{{"n", 3}}.dump(), kIngest);
  expect_error(key_full, 429, "client_queue_full", "");
  EXPECT_EQ(key_full.headers.at("Retry-After"), "1");
  const HttpReply queue_full = client().post("/v1/episodes", json{{"n", 4}}.dump(), kIngest2);
  expect_error(queue_full, 503, "queue_full", "");
  EXPECT_TRUE(queue_full.headers.count("Retry-After"));
  // Reads are served while every worker is busy.
  EXPECT_EQ(client().get("/v1/log/entries").status, 200);
  latch_.release();
  EXPECT_EQ(a.get().json()["n"], 1);
  EXPECT_EQ(b.get().json()["n"], 2);
}

TEST_F(HttpServerTest, RateLimitPerKey) {
  config_.rate_per_s = 0.001;
  config_.rate_burst = 2;
  start();
  auto c = client();
  const std::map<std::string, std::string> auth{{"Authorization", std::string("Bearer ") + kAuditor}};
  const std::string path = "/v1/vehan/0x00000000000000000000000000000000000000b1";
  EXPECT_EQ(c.get(path, auth).status, 200);
  EXPECT_EQ(c.get(path, auth).status, 200);
  const HttpReply limited = c.get(path, auth);
  expect_error(limited, 429, "rate_limited", "");
  EXPECT_GE(std::stoi(limited.headers.at("Retry-After")), 1);
  EXPECT_EQ(c.get(path, {{"Authorization", std::string("Bearer ") + kIndexer}}).status, 200);  // another key
}

// Over its rate, a key's request is refused from its header: the server never reads the body.
TEST_F(HttpServerTest, RateLimitIsCheckedBeforeTheBodyIsRead) {
  config_.max_body_bytes = 8u << 20;
  config_.rate_per_s = 0.001;
  config_.rate_burst = 1;
  start();
  expect_error(client().post("/v1/devices", "{}", kIngest), 400, "missing_field", "typedData");  // the one token
  // Headers announcing ~8 MB and no body: 429 at once (when the limiter ran after the body read, the server
  // waited for the body until the read deadline, then closed without an answer).
  const HttpReply limited = client().raw("POST /v1/devices HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                         "Content-Length: 8000000\r\nAuthorization: Bearer " + std::string(kIngest) +
                                         "\r\n\r\n");
  ASSERT_EQ(limited.status, 429) << "no answer before the read deadline";
  expect_error(limited, 429, "rate_limited", "");
  EXPECT_GE(std::stoi(limited.headers.at("Retry-After")), 1);
  EXPECT_FALSE(limited.keep_alive);  // the unread body would be taken for the next request
  EXPECT_NE(client().get("/metrics").body.find("han_overload_refusals_total{reason=\"rate_limited\"} 1\n"),
            std::string::npos);
}

// The socket-less path (Dispatcher::dispatch, what the fuzz target drives) charges a request one token too.
TEST_F(HttpServerTest, DispatchChargesOneTokenPerRequest) {
  config_.rate_per_s = 0.001;
  config_.rate_burst = 2;
  ServerDeps deps;
  deps.config = config_;
  deps.registry = reg_.get();
  deps.clock = [] { return kNow; };
  Core core(std::move(deps));
  const std::string get = "GET /v1/vehan/0x00000000000000000000000000000000000000b1 HTTP/1.1\r\nHost: x\r\n"
                          "Authorization: Bearer " + std::string(kAuditor) + "\r\n\r\n";
  for (int i = 0; i < 2; ++i) {
    const auto ok = http::exchange(core, get);  // not std::exchange (found by ADL)
    ASSERT_TRUE(ok.answer);
    EXPECT_EQ(ok.answer->status, 200) << "request " << i << ": " << ok.answer->body.dump();
  }
  const auto limited = http::exchange(core, get);  // not std::exchange (found by ADL)
  ASSERT_TRUE(limited.answer);
  EXPECT_EQ(limited.answer->status, 429);
  EXPECT_EQ(limited.answer->body.value("error", ""), "rate_limited");
  EXPECT_NE(core.metrics.text().find("han_overload_refusals_total{reason=\"rate_limited\"} 1\n"), std::string::npos);
}

// HEAD is GET without the body (RFC 9110 §9.3.2): the same status and headers, Content-Length that of the
// GET body, and not one byte after the header, so a pipelined request after it is read correctly.
TEST_F(HttpServerTest, HeadAnswersTheGetHeadersWithoutABody) {
  start();
  const std::string vehan = "/v1/vehan/0x00000000000000000000000000000000000000b1";
  struct Read {
    std::string path, key;
  };
  for (const Read& r : {Read{"/healthz", ""}, Read{"/v1/log/entries", ""}, Read{vehan, kAuditor}}) {
    const std::string auth = r.key.empty() ? "" : "Bearer " + r.key;
    const HttpReply got = client().get(r.path, auth.empty() ? std::map<std::string, std::string>{}
                                                            : std::map<std::string, std::string>{{"Authorization", auth}});
    ASSERT_EQ(got.status, 200) << r.path << ": " << got.body;
    const std::string head = "HTTP/1.1 200 OK\r\n";
    const std::string bytes = wire("HEAD " + r.path + " HTTP/1.1\r\nHost: x\r\n" +
                                   (auth.empty() ? "" : "Authorization: " + auth + "\r\n") + "\r\n" +
                                   "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    ASSERT_EQ(bytes.rfind(head, 0), 0u) << r.path << ": " << bytes;
    const std::size_t end = bytes.find("\r\n\r\n");
    ASSERT_NE(end, std::string::npos) << bytes;
    const std::string header = bytes.substr(0, end + 2);
    EXPECT_NE(header.find("Content-Type: application/json\r\n"), std::string::npos) << header;
    EXPECT_NE(header.find("Content-Length: " + std::to_string(got.body.size()) + "\r\n"), std::string::npos)
        << r.path << ": " << header;
    // Right after the HEAD answer's blank line comes the pipelined GET's answer: no body in between.
    EXPECT_EQ(bytes.compare(end + 4, head.size(), head), 0) << r.path << ": " << bytes;
  }
  // Refusals to a HEAD have no body either; HEAD on a POST-only path is 405 like any other method.
  for (const auto& [path, status] : std::vector<std::pair<std::string, std::string>>{
           {"/v1/nothing", "404"}, {"/v1/devices", "405"}, {vehan, "401"}}) {
    const std::string bytes = wire("HEAD " + path + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(bytes.rfind("HTTP/1.1 " + status + " ", 0), 0u) << path << ": " << bytes;
    EXPECT_EQ(bytes.find("\r\n\r\n"), bytes.size() - 4) << path << ": " << bytes;
  }
  // A 405 names HEAD among the methods of a path with a GET route.
  const HttpReply other = client().request("DELETE", "/v1/log/checkpoint");
  expect_error(other, 405, "method_not_allowed", "method");
  EXPECT_NE(other.json().value("detail", "").find("allowed: GET, HEAD, POST"), std::string::npos) << other.body;
  const std::string m = client().get("/metrics").body;
  EXPECT_NE(m.find("han_http_requests_total{method=\"HEAD\",route=\"/healthz\",status=\"200\"} 1\n"),
            std::string::npos) << m;
  EXPECT_NE(m.find("han_http_requests_total{method=\"HEAD\",route=\"unmatched\",status=\"405\"} 1\n"),
            std::string::npos) << m;
}

// Signing a checkpoint may wait on every co-signer of a quorum (quorum.timeout_ms): it runs on a worker,
// so the I/O thread keeps serving while it waits. With one I/O thread, a checkpoint held on the latch must
// not hold /healthz (the wait_for only bounds how long a regression hangs the test).
TEST_F(HttpServerTest, CheckpointSigningDoesNotHoldTheIoThread) {
  config_.io_threads = 1;
  ASSERT_TRUE(reg_->add_api_key("admin", registry::Role::admin, kAdmin, kNow).ok());
  EpisodeBackend b;
  b.make_checkpoint = [this] {
    latch_.wait();
    return Answer{201, {{"treeSize", 0}}, {}};
  };
  start(std::move(b));
  auto cp = std::async(std::launch::async, [this] { return client().post("/v1/log/checkpoint", "", kAdmin); });
  latch_.wait_entered(1);
  auto health = std::async(std::launch::async, [this] { return client().get("/healthz"); });
  const bool answered = health.wait_for(std::chrono::seconds(20)) == std::future_status::ready;
  latch_.release();
  EXPECT_TRUE(answered) << "/healthz waited for the checkpoint's signing";
  EXPECT_EQ(health.get().status, 200);
  EXPECT_EQ(cp.get().status, 201);
}

TEST_F(HttpServerTest, ShutdownFinishesAdmittedWorkAndRefusesNew) {
  start(held_backend());
  auto a = std::async(std::launch::async, [this] { return client().post("/v1/episodes", json{{"n", 7}}.dump(), kIngest); });
  latch_.wait_entered(1);
  auto idle = client();
  ASSERT_EQ(idle.get("/healthz").status, 200);
  const auto port = server_->port();
  auto stopping = std::async(std::launch::async, [this] { server_->shutdown(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // Draining: a request on a kept-alive connection is refused with 503 (or the connection is gone).
  const HttpReply late = idle.post("/v1/episodes", json{{"n", 8}}.dump(), kIngest);
  if (late.status != 0) expect_error(late, 503, "shutting_down", "");
  latch_.release();
  const HttpReply done = a.get();
  EXPECT_EQ(done.status, 201);
  EXPECT_EQ(done.json()["n"], 7);
  stopping.get();
  EXPECT_EQ(HttpClient("127.0.0.1", port).get("/healthz").status, 0);  // nothing listens any more
}

}  // namespace
}  // namespace han::gateway::http
