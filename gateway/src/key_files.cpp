#include "han/gateway/key_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <sstream>

#include "han/eip712/json_strict.h"
#include "han/eip712/keystore.h"
#include "han/eip712/random.h"
#include "secret_buffer.h"

namespace han::gateway {

SecretString::~SecretString() { secure_wipe(s_.data(), s_.size()); }

namespace {

// One descriptor, opened without following a link, checked by fstat on that same descriptor.
struct PrivateFd {
  int fd = -1;
  ~PrivateFd() {
    if (fd >= 0) ::close(fd);
  }
};

Status open_private(const std::string& path, PrivateFd& out, std::size_t max_bytes) {
  out.fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (out.fd < 0) {
    const bool link = errno == ELOOP;
    return make_error("key_file_unreadable", "cannot open " + path + (link ? " (a symbolic link)" : ""), "path");
  }
  struct stat st {};
  if (::fstat(out.fd, &st) != 0) return make_error("key_file_unreadable", "cannot stat " + path, "path");
  if (!S_ISREG(st.st_mode)) return make_error("key_file_unreadable", path + " is not a regular file", "path");
  const unsigned mode = st.st_mode & 07777;
  if (mode != 0600 && mode != 0400) {
    std::ostringstream msg;
    msg << path << " has mode 0" << std::oct << mode << "; key and password files must be 0600 (chmod 600 " << path
        << ")";
    return make_error("key_file_mode", msg.str(), "path");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    return make_error("key_file_too_large", path + " is larger than " + std::to_string(max_bytes) + " bytes", "path");
  }
  return ok_status();
}

}  // namespace

Result<std::string> read_private_file(const std::string& path, std::size_t max_bytes) {
  PrivateFd f;
  if (auto s = open_private(path, f, max_bytes); !s) return s.error();
  std::string out;
  std::array<char, 4096> buf{};
  ssize_t got = 0;
  while ((got = ::read(f.fd, buf.data(), buf.size())) > 0 && out.size() <= max_bytes) {
    out.append(buf.data(), static_cast<std::size_t>(got));
  }
  if (got < 0) return make_error("key_file_unreadable", "cannot read " + path, "path");
  if (out.size() > max_bytes) return make_error("key_file_too_large", path + " grew while being read", "path");
  return out;
}

Result<SecretString> read_password_file(const std::string& path) {
  PrivateFd f;
  ScratchBuffer buf;
  if (auto s = open_private(path, f, buf.b.size() - 1); !s) return s.error();
  ssize_t got = 0;
  while (buf.n < buf.b.size() && (got = ::read(f.fd, buf.b.data() + buf.n, buf.b.size() - buf.n)) > 0) {
    buf.n += static_cast<std::size_t>(got);
  }
  if (got < 0) return make_error("key_file_unreadable", "cannot read password file " + path, "path");
  if (buf.n == buf.b.size()) return make_error("key_file_too_large", "password file " + path + " is too long", "path");
  SecretString pw(strip_newline(buf.view()));
  if (pw.empty()) return make_error("password_empty", "password file " + path + " is empty", "path");
  return pw;
}

Result<PrivateKey> load_keystore_file(const std::string& path, const SecretString& password) {
  auto text = read_private_file(path);
  if (!text) return text.error();
  auto ks = eip712::parse_json_strict(*text);  // duplicate keys refused; errors never quote the input
  if (!ks) return make_error("invalid_keystore", path + " is not valid JSON: " + ks.error().detail, "path");
  auto key = eip712::decrypt_keystore(*ks, password.view());
  if (!key) {
    const auto& e = key.error();
    return make_error(e.code, path + ": " + (e.field.empty() ? "" : e.field + ": ") + e.detail, e.field);
  }
  return std::move(key).value();
}

Status write_new_private_file(const std::string& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return make_error("key_file_exists", path + " exists already", "path");
    return make_error("key_file_unwritable", "cannot create " + path, "path");
  }
  bool ok = ::fchmod(fd, 0600) == 0;  // the umask can only narrow the mode; make it exact
  for (std::size_t done = 0; ok && done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    ok = n > 0;
    done += ok ? static_cast<std::size_t>(n) : 0;
  }
  ok = ok && ::fsync(fd) == 0;
  if (::close(fd) != 0 || !ok) return make_error("key_file_unwritable", "cannot write " + path, "path");
  return ok_status();
}

Result<Address> create_dev_keystore(const std::string& keystore_path, const std::string& password_path,
                                    const eip712::ScryptParams& params) {
  std::array<std::uint8_t, 24> raw{};
  random_bytes(raw);
  std::string text = to_hex(raw).substr(2) + "\n";  // 48 hex digits: 192 random bits
  secure_wipe(raw.data(), raw.size());
  const SecretString password(std::string_view(text).substr(0, text.size() - 1));
  const Status wrote = write_new_private_file(password_path, text);
  secure_wipe(text.data(), text.size());
  if (!wrote) return wrote.error();
  const PrivateKey key = PrivateKey::generate();
  std::string ks = eip712::encrypt_keystore(key, password.view(), params).dump(2) + "\n";
  if (auto s = write_new_private_file(keystore_path, ks); !s) return s.error();
  return key.address();
}

}  // namespace han::gateway
