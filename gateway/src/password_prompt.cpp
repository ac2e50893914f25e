// A password from the terminal, echo off, never through a std::string.
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include "han/gateway/key_files.h"
#include "secret_buffer.h"

namespace han::gateway {

namespace {

struct TtyFd {
  int fd = -1;
  ~TtyFd() {
    if (fd >= 0) ::close(fd);
  }
};

// One line with echo off; the terminal is restored afterwards.
Result<SecretString> read_tty_line(int fd, const std::string& prompt) {
  termios old{};
  if (::tcgetattr(fd, &old) != 0) return make_error("no_terminal", "cannot read the terminal; use --password-file");
  termios quiet = old;
  quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
  if (::write(fd, prompt.data(), prompt.size()) < 0 || ::tcsetattr(fd, TCSAFLUSH, &quiet) != 0) {
    return make_error("no_terminal", "cannot turn off terminal echo; use --password-file");
  }
  ScratchBuffer line;
  char c = 0;
  while (line.n < line.b.size() && ::read(fd, &c, 1) == 1 && c != '\n') line.b[line.n++] = c;
  c = 0;
  ::tcsetattr(fd, TCSAFLUSH, &old);
  if (::write(fd, "\n", 1) < 0) { /* the newline is cosmetic */
  }
  return SecretString(strip_newline(line.view()));
}

}  // namespace

Result<SecretString> prompt_password(const std::string& prompt, bool confirm) {
  TtyFd tty{::open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC)};
  if (tty.fd < 0) return make_error("no_terminal", "no terminal to ask for the password; use --password-file");
  auto first = read_tty_line(tty.fd, prompt);
  if (!first) return first.error();
  if (confirm) {
    auto again = read_tty_line(tty.fd, "Repeat password: ");
    if (!again) return again.error();
    if (again->view() != first->view()) return make_error("passwords_differ", "passwords do not match");
  }
  if (first->empty()) return make_error("password_empty", "empty password refused");
  return first;
}

}  // namespace han::gateway
