#include "hardhat_node.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace han::test {

namespace {
// Reads one line from `fd` within `ms`; false on timeout or EOF.
bool read_line(int fd, std::string& line, int ms) {
  line.clear();
  char c = 0;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, ms) <= 0) return false;
    if (read(fd, &c, 1) != 1) return false;
    if (c == '\n') return true;
    line.push_back(c);
  }
}
}  // namespace

HardhatNode::HardhatNode() {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) {
    error_ = "pipe failed";
    return;
  }
  pid_ = fork();
  if (pid_ == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[1]);
    close(out[0]);
    const std::string script = std::string(HAN_SOURCE_DIR) + "/tests/chain/start_node.mjs";
    execlp("node", "node", script.c_str(), static_cast<char*>(nullptr));
    std::printf("FAILED: cannot run node (install Node.js: scripts/setup.sh)\n");
    std::fflush(stdout);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  stdin_fd_ = in[1];
  std::string line;
  const bool got = read_line(out[0], line, 150000);
  close(out[0]);
  if (got && line.rfind("READY ", 0) == 0) {
    url_ = line.substr(6);
  } else {
    error_ = got ? line : "start_node.mjs printed nothing within 150 s";
  }
}

HardhatNode::~HardhatNode() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  if (stdin_fd_ >= 0) close(stdin_fd_);
  int status = 0;
  waitpid(pid_, &status, 0);
}

}  // namespace han::test
