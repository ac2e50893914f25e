// A hardhat@2 node for one test suite: started through tests/chain/start_node.mjs on a free 127.0.0.1 port,
// stopped (SIGTERM, then its stdin closes) when the object goes. Start failures are test failures.
#pragma once

#include <string>
#include <sys/types.h>

namespace han::test {

class HardhatNode {
 public:
  HardhatNode();
  ~HardhatNode();
  HardhatNode(const HardhatNode&) = delete;
  HardhatNode& operator=(const HardhatNode&) = delete;

  /// http://127.0.0.1:PORT, or empty when the node did not start (error() says why).
  const std::string& url() const { return url_; }
  const std::string& error() const { return error_; }

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  std::string url_;
  std::string error_;
};

}  // namespace han::test
