// Internal: a co-signer's own copy of the leader's log leaves (the attestation digests), the tree it has
// co-signed checkpoints of. A file of 32-byte leaves, appended and fsync-ed before any checkpoint over them
// is signed; a torn tail (a crash mid-append) is dropped on open. The co-signer checks every checkpoint
// against it: the leaves it holds must be the prefix of the leader's (else `log_fork`), the root over them
// must be the leader's, so it never signs a forked tree or a root it did not compute itself.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "han/eip712/bytes.h"
#include "han/eip712/result.h"
#include "han/registry/merkle.h"

namespace han::gateway {

class CosignLog {
 public:
  /// Opens (creating, mode 0600) the file at `path`.
  static Result<std::unique_ptr<CosignLog>> open(const std::string& path);
  ~CosignLog();
  CosignLog(const CosignLog&) = delete;
  CosignLog& operator=(const CosignLog&) = delete;

  std::uint64_t size() const { return leaves_.size(); }
  const Bytes32& leaf(std::uint64_t i) const { return leaves_[i]; }
  /// RFC 6962 root of the first `size` leaves held, followed by `more` (the leaves it does not hold yet).
  /// O(|more| + log n) when `size` is every leaf held (each checkpoint extends the tree); a smaller size
  /// (an older checkpoint proposed again) rehashes its prefix.
  Bytes32 root_with(std::uint64_t size, const std::vector<Bytes32>& more) const;
  /// Appends `leaves` and fsyncs (`cosign_log_write` on failure: nothing may be signed then).
  Status append(const std::vector<Bytes32>& leaves);

 private:
  CosignLog(int fd, std::vector<Bytes32> leaves);
  int fd_ = -1;
  std::vector<Bytes32> leaves_;
  registry::merkle::RootAccumulator held_;  ///< the subtrees over every leaf held, kept with leaves_
};

}  // namespace han::gateway
