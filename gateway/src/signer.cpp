#include "han/gateway/signer.h"

#include "han/gateway/key_files.h"

namespace han::gateway {

OracleSigner::OracleSigner(std::vector<PrivateKey> keys) : keys_(std::move(keys)) {
  for (const auto& k : keys_) addresses_.push_back(k.address());
}

Result<std::shared_ptr<OracleSigner>> OracleSigner::from_keystore(const std::string& keystore_path,
                                                                  const std::string& password_file) {
  auto password = read_password_file(password_file);
  if (!password) return password.error();
  auto key = load_keystore_file(keystore_path, *password);
  if (!key) return key.error();
  std::vector<PrivateKey> keys;
  keys.push_back(std::move(*key));
  return from_keys(std::move(keys));
}

std::shared_ptr<OracleSigner> OracleSigner::from_keys(std::vector<PrivateKey> keys) {
  return std::shared_ptr<OracleSigner>(new OracleSigner(std::move(keys)));
}

Result<std::vector<Signature>> OracleSigner::sign(const Bytes32& digest) const {
  if (keys_.empty()) return make_error("no_oracle_key", "no oracle key is loaded");
  std::vector<Signature> out;
  out.reserve(keys_.size());
  for (const auto& k : keys_) {
    out.push_back(sign_digest(k, digest));
    made_.fetch_add(1);
  }
  return out;
}

registry::Signer OracleSigner::registry_signer() const {
  return [this](const Bytes32& digest) { return sign(digest); };
}

}  // namespace han::gateway
