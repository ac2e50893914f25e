// chain::http_request's deadline covers the name lookup as well as connect, write and read (docs/hardening.md
// G21). No DNS server can be made to hang offline, so a lookup that hangs is a replaced resolver
// (detail::Resolve); what the real one does is tested with a numeric host and a name that cannot resolve.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "han/chain/http_client.h"
#include "http_resolve.h"
#include "loopback_listener.h"

using namespace han;
using namespace han::chain;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

// A loopback listener. `answer` false: it never accepts (the kernel still completes the handshake), so a
// request connects and then waits for an answer that never comes; true: one request gets "200 ok".
class Listener {
 public:
  explicit Listener(bool answer) : fd_(test::listen_on_loopback(port_, 4)) {
    if (answer) thread_ = std::thread([this] { answer_one(); });
  }
  ~Listener() {
    ::shutdown(fd_, SHUT_RDWR);
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  std::string port() const { return std::to_string(port_); }
  detail::Endpoints endpoints() const {
    return {boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port_)};
  }

 private:
  void answer_one() {
    const int c = ::accept(fd_, nullptr, nullptr);
    if (c < 0) return;
    std::string in;
    char buf[4096];
    while (in.find("\r\n\r\n") == std::string::npos) {
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n <= 0) break;
      in.append(buf, static_cast<std::size_t>(n));
    }
    const std::string out = "HTTP/1.1 200 OK\r\nContent-Length: 2\r\nConnection: close\r\n\r\nok";
    ::send(c, out.data(), out.size(), MSG_NOSIGNAL);
    ::close(c);
  }

  std::uint16_t port_ = 0;
  int fd_ = -1;
  std::thread thread_;
};

HttpRequest get(milliseconds timeout) {
  HttpRequest r;
  r.target = "/healthz";
  r.timeout = timeout;
  return r;
}

// A resolver that answers `endpoints` after `delay` (a DNS server that is slow, or drops queries until
// getaddrinfo gives up).
detail::Resolve slow_resolver(milliseconds delay, Result<detail::Endpoints> answer) {
  return [delay, answer](const std::string&, const std::string&) {
    std::this_thread::sleep_for(delay);
    return answer;
  };
}

// A request that failed as the client reports an unreachable server, its detail holding `says`.
void expect_unreachable(const Result<HttpResponse>& r, const std::string& says) {
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "http_unreachable");
  EXPECT_EQ(r.error().field, "url");
  EXPECT_NE(r.error().detail.find(says), std::string::npos) << r.error().detail;
}

long long ms_since(Clock::time_point began) {
  return std::chrono::duration_cast<milliseconds>(Clock::now() - began).count();
}

// Before, the lookup was a blocking resolve ahead of the deadline: a hanging one held the caller (a
// co-signer request, an RPC call) as long as getaddrinfo took, whatever `timeout` said.
TEST(HttpClient, NameLookupThatHangsIsCutAtTheTimeout) {
  const auto hangs = slow_resolver(milliseconds(3000), make_error("http_unreachable", "gave up", "url"));
  const auto began = Clock::now();
  const auto r = detail::http_request(HttpUrl{"cosigner.example", "8080", "/"}, get(milliseconds(300)), hangs);
  const auto took = ms_since(began);
  expect_unreachable(r, "name resolution timed out");
  EXPECT_LT(took, 1500) << took << " ms";
}

// One deadline for the lookup and the exchange: a slow lookup leaves the rest less time, not a new timeout.
TEST(HttpClient, LookupAndExchangeShareOneDeadline) {
  Listener silent(false);
  const auto slow = slow_resolver(milliseconds(1000), silent.endpoints());
  const auto began = Clock::now();
  const auto r = detail::http_request(HttpUrl{"cosigner.example", silent.port(), "/"}, get(milliseconds(1200)), slow);
  const auto took = ms_since(began);
  expect_unreachable(r, "http://cosigner.example:");
  EXPECT_GE(took, 1100) << took << " ms";
  EXPECT_LT(took, 1800) << took << " ms (a timeout of its own after the lookup: 2200)";
}

// A numeric host is no lookup: the resolver is not asked, and the request is answered.
TEST(HttpClient, NumericHostNeedsNoLookup) {
  Listener server(true);
  std::atomic<int> asked{0};
  const detail::Resolve counting = [&asked](const std::string&, const std::string&) -> Result<detail::Endpoints> {
    ++asked;
    return make_error("http_unreachable", "not expected", "url");
  };
  const auto r = detail::http_request(HttpUrl{"127.0.0.1", server.port(), "/"}, get(milliseconds(5000)), counting);
  ASSERT_TRUE(r.ok()) << r.error().detail;
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "ok");
  EXPECT_EQ(asked, 0);
}

// The real resolver: a numeric host works through the public call; a name that cannot resolve (RFC 6761
// .invalid) fails as http_unreachable naming the URL, within the timeout whether DNS answers or not.
TEST(HttpClient, RealResolverNumericHostWorksAndAnUnresolvableNameFailsInTime) {
  Listener server(true);
  const auto ok = http_request(HttpUrl{"127.0.0.1", server.port(), "/"}, get(milliseconds(5000)));
  ASSERT_TRUE(ok.ok()) << ok.error().detail;
  EXPECT_EQ(ok->status, 200);
  const auto began = Clock::now();
  const auto r = http_request(HttpUrl{"no-such-host.invalid", "80", "/"}, get(milliseconds(2000)));
  const auto took = ms_since(began);
  expect_unreachable(r, "http://no-such-host.invalid:80");
  EXPECT_LT(took, 3000) << took << " ms";
}

}  // namespace
