// The accept loop out of file descriptors (EMFILE): it must log, back off and recover, not spin silently.
// A forked child serves with RLIMIT_NOFILE just above what it holds (alone in this program, so the fork
// happens before any thread exists); the test fills it with connections, waits for the child's
// `accept_failed` log line, closes them and expects the child to serve again. Whether it still spins
// (the CPU it burns) is not asserted: that would be a timing test (docs/hardening.md).
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "han/gateway/http/server.h"
#include "http_client.h"

namespace han::gateway::http {
namespace {

int highest_open_fd() {
  int high = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
    high = std::max(high, std::stoi(e.path().filename().string()));
  }
  return high;
}

[[noreturn]] void serve_with_few_descriptors(const std::filesystem::path& dir, int port_fd, int log_fd) {
  ::dup2(log_fd, STDOUT_FILENO);  // spdlog's default sink: the JSON log lines go to the parent
  // Descriptors inherited from whatever started the test (high numbers would leave room below the limit).
  std::vector<int> inherited;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) inherited.push_back(std::stoi(e.path().filename().string()));
  for (int fd : inherited) {
    if (fd > STDERR_FILENO && fd != port_fd) ::close(fd);
  }
  auto reg = registry::Registry::open((dir / "r.db").string(), {}).value();
  ServerDeps deps;
  deps.config.listen = "127.0.0.1:0";
  deps.config.io_threads = 1;
  deps.config.validator_workers = 1;
  deps.config.read_timeout_ms = 120000;  // accepted connections hold their descriptor
  deps.config.header_timeout_ms = 120000;
  deps.registry = reg.get();
  deps.oracle_address = "0x0000000000000000000000000000000000000001";
  auto server = Server::start(std::move(deps)).value();
  rlimit lim{};
  ::getrlimit(RLIMIT_NOFILE, &lim);
  lim.rlim_cur = static_cast<rlim_t>(highest_open_fd() + 1 + 4);  // room for four connections
  ::setrlimit(RLIMIT_NOFILE, &lim);
  const std::uint16_t port = server->port();
  if (::write(port_fd, &port, sizeof port) != sizeof port) ::_exit(3);
  for (;;) ::pause();
}

int connect_to(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Reads the child's log until a line holds `what`, for at most `limit_ms` without any output.
bool log_shows(int fd, const std::string& what, int limit_ms, std::string& seen) {
  char buf[4096];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, limit_ms) <= 0) return false;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) return false;
    seen.append(buf, static_cast<std::size_t>(n));
    if (seen.find(what) != std::string::npos) return true;
  }
}

TEST(AcceptErrors, OutOfDescriptorsIsLoggedAndTheServerServesAgain) {
  const auto dir = std::filesystem::temp_directory_path() / ("han_accept_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  int port_pipe[2], log_pipe[2];
  ASSERT_EQ(::pipe(port_pipe), 0);
  ASSERT_EQ(::pipe(log_pipe), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(port_pipe[0]);
    ::close(log_pipe[0]);
    serve_with_few_descriptors(dir, port_pipe[1], log_pipe[1]);
  }
  ::close(port_pipe[1]);
  ::close(log_pipe[1]);
  std::uint16_t port = 0;
  ASSERT_EQ(::read(port_pipe[0], &port, sizeof port), static_cast<ssize_t>(sizeof port));

  // Twelve connections: the kernel completes them all (the backlog), the child can accept four.
  std::vector<int> held;
  for (int i = 0; i < 12; ++i) held.push_back(connect_to(port));
  for (int fd : held) EXPECT_GE(fd, 0);
  std::string log;
  EXPECT_TRUE(log_shows(log_pipe[0], "\"msg\":\"accept_failed\"", 20000, log)) << log;
  EXPECT_NE(log.find("Too many open files"), std::string::npos) << log;

  // Descriptors freed: the queued connections are taken (and closed by their clients), then a new one served.
  for (int fd : held) ::close(fd);
  test::HttpClient c("127.0.0.1", port);
  const test::HttpReply r = c.get("/healthz");
  EXPECT_EQ(r.status, 200) << r.body;

  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(port_pipe[0]);
  ::close(log_pipe[0]);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace han::gateway::http
