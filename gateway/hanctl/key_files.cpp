#include "key_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.h"

namespace hanctl {
namespace fs = std::filesystem;

void SecretString::wipe() {
  han::secure_wipe(s_.data(), s_.size());
  s_.clear();
}

namespace {

std::string strip_newline(std::string s) {
  if (!s.empty() && s.back() == '\n') s.pop_back();
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

// Reads one line from the terminal with echo off; restores the terminal even on error.
std::string read_tty_line(int fd, const std::string& prompt) {
  termios old{};
  if (tcgetattr(fd, &old) != 0) throw ExitError{2, "cannot read the terminal; use --password-file"};
  termios quiet = old;
  quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
  if (write(fd, prompt.data(), prompt.size()) < 0 || tcsetattr(fd, TCSAFLUSH, &quiet) != 0)
    throw ExitError{2, "cannot turn off terminal echo; use --password-file"};
  std::string line;
  char c = 0;
  while (read(fd, &c, 1) == 1 && c != '\n') line.push_back(c);
  tcsetattr(fd, TCSAFLUSH, &old);
  if (write(fd, "\n", 1) < 0) { /* the newline is cosmetic */ }
  return strip_newline(std::move(line));
}

}  // namespace

SecretString read_password_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ExitError{2, "cannot read password file " + path.string()};
  std::ostringstream ss;
  ss << in.rdbuf();
  SecretString pw(strip_newline(ss.str()));
  std::string buffer = ss.str();
  han::secure_wipe(buffer.data(), buffer.size());
  if (pw.empty()) throw ExitError{2, "password file " + path.string() + " is empty"};
  return pw;
}

SecretString prompt_password(const std::string& prompt, bool confirm) {
  int fd = open("/dev/tty", O_RDWR | O_NOCTTY);
  if (fd < 0) throw ExitError{2, "no terminal to ask for the password; use --password-file"};
  SecretString first(read_tty_line(fd, prompt));
  if (confirm) {
    SecretString again(read_tty_line(fd, "Repeat password: "));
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
    msg << path.string() << " has mode 0" << std::oct << mode << "; keys must be mode 0600 (chmod 600 "
        << path.string() << ")";
    throw ExitError{2, msg.str()};
  }
}

han::PrivateKey load_keystore(const fs::path& path, const SecretString& password) {
  require_mode_0600(path);
  nlohmann::json ks;
  try {
    ks = nlohmann::json::parse(read_input(path.string()));
  } catch (const nlohmann::json::parse_error&) {
    throw ExitError{2, path.string() + " is not valid JSON"};
  }
  auto key = han::eip712::decrypt_keystore(ks, password.view());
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
  try {
    return nlohmann::json::parse(read_input(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw ExitError{2, (file == "-" ? std::string("stdin") : file) + ": invalid JSON: " + e.what()};
  }
}

}  // namespace hanctl
