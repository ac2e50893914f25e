#include "cosign_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "han/registry/merkle.h"

namespace han::gateway {

namespace {

Error write_error(const std::string& what) {
  return make_error("cosign_log_write", "co-signer log: " + what + ": " + std::strerror(errno), "cosign_log");
}

Result<std::vector<Bytes32>> read_leaves(int fd, const std::string& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return write_error("cannot stat " + path);
  const std::uint64_t whole = static_cast<std::uint64_t>(st.st_size) / 32;
  if (static_cast<std::uint64_t>(st.st_size) != whole * 32 && ::ftruncate(fd, static_cast<off_t>(whole * 32)) != 0)
    return write_error("cannot drop the torn tail of " + path);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(whole * 32));
  std::size_t done = 0;
  while (done < buf.size()) {  // in as few reads as the kernel allows, not one per leaf
    const ssize_t n = ::pread(fd, buf.data() + done, buf.size() - done, static_cast<off_t>(done));
    if (n <= 0) return write_error("cannot read " + path);
    done += static_cast<std::size_t>(n);
  }
  std::vector<Bytes32> out(whole);
  for (std::uint64_t i = 0; i < whole; ++i) std::memcpy(out[i].bytes.data(), buf.data() + i * 32, 32);
  return out;
}

}  // namespace

Result<std::unique_ptr<CosignLog>> CosignLog::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) return write_error("cannot open " + path);
  auto leaves = read_leaves(fd, path);
  if (!leaves) {
    ::close(fd);
    return leaves.error();
  }
  return std::unique_ptr<CosignLog>(new CosignLog(fd, std::move(*leaves)));
}

CosignLog::~CosignLog() {
  if (fd_ >= 0) ::close(fd_);
}

CosignLog::CosignLog(int fd, std::vector<Bytes32> leaves) : fd_(fd), leaves_(std::move(leaves)) {
  for (const auto& l : leaves_) held_.push(registry::merkle::leaf_hash(l.view()));
}

Bytes32 CosignLog::root_with(std::uint64_t size, const std::vector<Bytes32>& more) const {
  registry::merkle::RootAccumulator acc;
  if (size == leaves_.size()) {
    acc = held_;
  } else {
    for (std::uint64_t i = 0; i < size; ++i) acc.push(registry::merkle::leaf_hash(leaves_[i].view()));
  }
  for (const auto& d : more) acc.push(registry::merkle::leaf_hash(d.view()));
  return acc.root();
}

Status CosignLog::append(const std::vector<Bytes32>& leaves) {
  if (leaves.empty()) return ok_status();
  std::vector<std::uint8_t> buf;
  buf.reserve(leaves.size() * 32);
  for (const auto& l : leaves) buf.insert(buf.end(), l.bytes.begin(), l.bytes.end());
  const off_t at = static_cast<off_t>(leaves_.size() * 32);
  std::size_t done = 0;
  while (done < buf.size()) {
    const ssize_t n = ::pwrite(fd_, buf.data() + done, buf.size() - done, at + static_cast<off_t>(done));
    if (n <= 0) return write_error("cannot append");
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd_) != 0) return write_error("cannot sync");
  leaves_.insert(leaves_.end(), leaves.begin(), leaves.end());
  for (const auto& l : leaves) held_.push(registry::merkle::leaf_hash(l.view()));
  return ok_status();
}

}  // namespace han::gateway
