// The oracle key(s) (SPEC §3.3). Signs only digests the caller has reserved in the signing record;
// counts every signature it makes (tests and /metrics read the count). A vector of signatures so that a
// quorum of m oracle keys can follow without changing callers.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "han/eip712/secp256k1.h"
#include "han/registry/registry.h"

namespace han::gateway {

class OracleSigner {
 public:
  /// The key of a V3 keystore, decrypted with the password in `password_file` (both owner-only files).
  static Result<std::shared_ptr<OracleSigner>> from_keystore(const std::string& keystore_path,
                                                             const std::string& password_file);
  /// From keys already in memory (tests, tools).
  static std::shared_ptr<OracleSigner> from_keys(std::vector<PrivateKey> keys);

  /// One signature per oracle key over `digest`, in key order.
  Result<std::vector<Signature>> sign(const Bytes32& digest) const;
  /// The oracle addresses, in key order.
  const std::vector<Address>& addresses() const { return addresses_; }
  /// Signatures made since construction (each key's signature counts once).
  std::uint64_t signatures_made() const { return made_.load(); }
  /// `sign` as the registry's checkpoint signer.
  registry::Signer registry_signer() const;

 private:
  explicit OracleSigner(std::vector<PrivateKey> keys);
  std::vector<PrivateKey> keys_;
  std::vector<Address> addresses_;
  mutable std::atomic<std::uint64_t> made_{0};
};

}  // namespace han::gateway
