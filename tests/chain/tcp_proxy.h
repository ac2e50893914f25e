// A loopback TCP forwarder in front of the hardhat node, so that a test can take "the node" away (its
// listener closed: connections refused) and bring it back on the same port while the node keeps its state.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>

namespace han::test {

class TcpProxy {
 public:
  /// Forwards 127.0.0.1:<a free port> to 127.0.0.1:`target_port`; up at once.
  explicit TcpProxy(unsigned short target_port) : target_(target_port) { up(); }
  ~TcpProxy() { down(); }
  TcpProxy(const TcpProxy&) = delete;
  TcpProxy& operator=(const TcpProxy&) = delete;

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  bool is_up() const { return listen_fd_ >= 0; }

  /// Listens again on the same port (the first call picks it).
  void up() {
    if (listen_fd_ >= 0) return;
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a = loopback(port_);
    socklen_t len = sizeof a;
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 64) != 0 ||
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      ::close(listen_fd_);
      listen_fd_ = -1;
      return;
    }
    port_ = ntohs(a.sin_port);
    running_ = true;
    accept_thread_ = std::thread([this] { accept_loop(); });
  }

  /// Closes the listener: new connections are refused (connections in flight finish).
  void down() {
    if (listen_fd_ < 0) return;
    running_ = false;
    accept_thread_.join();
    ::close(listen_fd_);
    listen_fd_ = -1;
  }

 private:
  static sockaddr_in loopback(unsigned short port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }

  void accept_loop() {
    while (running_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const int client = ::accept(listen_fd_, nullptr, nullptr);
      if (client >= 0) std::thread([client, target = target_] { pipe(client, target); }).detach();
    }
  }

  // Copies bytes both ways until either side closes (one JSON-RPC call per connection).
  static void pipe(int client, unsigned short target) {
    const int node = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a = loopback(target);
    if (node >= 0 && ::connect(node, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      pollfd fds[2] = {{client, POLLIN, 0}, {node, POLLIN, 0}};
      char buf[65536];
      bool open = true;
      while (open && ::poll(fds, 2, 30000) > 0) {
        for (int i = 0; i < 2 && open; ++i) {
          if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
          const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
          open = n > 0 && write_all(fds[1 - i].fd, buf, static_cast<std::size_t>(n));
        }
      }
    }
    if (node >= 0) ::close(node);
    ::close(client);
  }

  static bool write_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);  // a closed peer: an error, not SIGPIPE
      if (w <= 0) return false;
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }

  unsigned short target_;
  unsigned short port_ = 0;
  int listen_fd_ = -1;
  std::atomic<bool> running_{false};
  std::thread accept_thread_;
};

}  // namespace han::test
