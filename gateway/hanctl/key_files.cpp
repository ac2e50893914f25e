#include "key_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "han/eip712/json_strict.h"

namespace hanctl {
namespace fs = std::filesystem;

SecretString::~SecretString() { han::secure_wipe(s_.data(), s_.size()); }

namespace {

std::string_view strip_newline(std::string_view s) {
  if (!s.empty() && s.back() == '\n') s.remove_suffix(1);
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

// A fixed buffer for secrets read from a file or the terminal; wiped when it goes out of scope.
struct ScratchBuffer {
  std::array<char, 4096> b{};
  std::size_t n = 0;
  ~ScratchBuffer() { han::secure_wipe(b.data(), b.size()); }
  std::string_view view() const { return {b.data(), n}; }
};

// Reads one line from the terminal with echo off; restores the terminal afterwards.
SecretString read_tty_line(int fd, const std::string& prompt) {
  termios old{};
  if (tcgetattr(fd, &old) != 0) throw ExitError{2, "cannot read the terminal; use --password-file"};
  termios quiet = old;
  quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
  if (write(fd, prompt.data(), prompt.size()) < 0 || tcsetattr(fd, TCSAFLUSH, &quiet) != 0)
    throw ExitError{2, "cannot turn off terminal echo; use --password-file"};
  ScratchBuffer line;
  char c = 0;
  while (line.n < line.b.size() && read(fd, &c, 1) == 1 && c != '\n') line.b[line.n++] = c;
  c = 0;
  tcsetattr(fd, TCSAFLUSH, &old);
  if (write(fd, "\n", 1) < 0) { /* the newline is cosmetic */
  }
  return SecretString(strip_newline(line.view()));
}

}  // namespace

SecretString read_password_file(const fs::path& path) {
  int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ExitError{2, "cannot read password file " + path.string()};
  ScratchBuffer buf;
  ssize_t got = 0;
  while (buf.n < buf.b.size() && (got = read(fd, buf.b.data() + buf.n, buf.b.size() - buf.n)) > 0)
    buf.n += static_cast<std::size_t>(got);
  close(fd);
  if (got < 0) throw ExitError{2, "cannot read password file " + path.string()};
  if (buf.n == buf.b.size()) throw ExitError{2, "password file " + path.string() + " is too long"};
  SecretString pw(strip_newline(buf.view()));
  if (pw.empty()) throw ExitError{2, "password file " + path.string() + " is empty"};
  return pw;
}

SecretString prompt_password(const std::string& prompt, bool confirm) {
  int fd = open("/dev/tty", O_RDWR | O_NOCTTY);
  if (fd < 0) throw ExitError{2, "no terminal to ask for the password; use --password-file"};
  SecretString first = read_tty_line(fd, prompt);
  if (confirm) {
    SecretString again = read_tty_line(fd, "Repeat password: ");
    if (again.view() != first.view()) {
      close(fd);
      throw ExitError{2, "passwords do not match"};
    }
  }
  close(fd);
  if (first.empty()) throw ExitError{2, "empty password refused"};
  return first;
}

void require_mode_0600(const fs::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw ExitError{2, "cannot read " + path.string()};
  if (!S_ISREG(st.st_mode)) throw ExitError{2, path.string() + " is not a regular file"};
  unsigned mode = st.st_mode & 0777;
  if (mode != 0600) {
    std::ostringstream msg;
    msg << path.string() << " has mode 0" << std::oct << mode << "; keys must be mode 0600 (chmod 600 " << path.string()
        << ")";
    throw ExitError{2, msg.str()};
  }
}

han::PrivateKey load_keystore(const fs::path& path, const SecretString& password) {
  require_mode_0600(path);
  auto ks = han::eip712::parse_json_strict(read_input(path.string()));
  if (!ks) throw ExitError{2, path.string() + " is not valid JSON: " + describe(ks.error())};
  auto key = han::eip712::decrypt_keystore(*ks, password.view());
  if (!key) {
    const auto& e = key.error();
    throw ExitError{2, path.string() + ": " + e.code + (e.field.empty() ? "" : " at " + e.field) + ": " + e.detail};
  }
  return std::move(key).value();
}

void write_new_private_file(const fs::path& path, const std::string& content) {
  int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw ExitError{2, "cannot create " + path.string() + (errno == EEXIST ? " (it exists already)" : "")};
  bool ok = fchmod(fd, 0600) == 0;  // the umask can only narrow the mode; make it exact
  for (std::size_t done = 0; ok && done < content.size();) {
    ssize_t n = write(fd, content.data() + done, content.size() - done);
    ok = n > 0;
    done += ok ? static_cast<std::size_t>(n) : 0;
  }
  ok = ok && fsync(fd) == 0;
  if (close(fd) != 0 || !ok) throw ExitError{2, "cannot write " + path.string()};
}

std::string read_input(const std::string& file) {
  std::ostringstream ss;
  if (file == "-") {
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ExitError{2, "cannot read " + file};
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const std::string& file) {
  auto doc = han::eip712::parse_json_strict(read_input(file));  // its errors never quote the input
  if (!doc) throw ExitError{2, (file == "-" ? std::string("stdin") : file) + ": invalid JSON: " + describe(doc.error())};
  return std::move(*doc);
}

}  // namespace hanctl
