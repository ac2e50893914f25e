// Registry: API keys, stored as SHA-256 hashes and compared in constant time.
#include <openssl/crypto.h>

#include "han/eip712/hash.h"
#include "registry_impl.h"

namespace han::registry {

namespace {
Bytes32 key_hash(std::string_view secret) {
  return sha256(ByteView(reinterpret_cast<const std::uint8_t*>(secret.data()), secret.size()));
}

std::optional<Role> parse_role(std::string_view s) {
  for (Role r : {Role::ingest, Role::indexer, Role::auditor, Role::admin}) {
    if (role_name(r) == s) return r;
  }
  return std::nullopt;
}
}  // namespace

Status Registry::add_api_key(const std::string& key_id, Role role, std::string_view secret, std::uint64_t created_at) {
  if (key_id.empty()) return make_error("invalid_key_id", "key id is empty", "key_id");
  if (secret.size() < 16) return make_error("weak_api_key", "API keys need at least 16 characters", "secret");
  return impl_->write([&](sql::Db& db) -> Status {
    auto& st = db.q("SELECT 1 FROM api_keys WHERE key_id = ?1", key_id);
    const bool exists = st.step();
    st.reset();
    if (exists) return make_error("key_id_exists", "an API key with this id exists", "key_id");
    db.q("INSERT INTO api_keys(key_id, role, key_hash, created_at) VALUES(?1, ?2, ?3, ?4)", key_id, role_name(role),
         key_hash(secret), created_at)
        .run();
    return ok_status();
  });
}

Status Registry::revoke_api_key(const std::string& key_id) {
  return impl_->write([&](sql::Db& db) -> Status {
    db.q("UPDATE api_keys SET revoked = 1 WHERE key_id = ?1", key_id).run();
    if (db.changes() != 1) return make_error("unknown_key_id", "no API key with this id", "key_id");
    return ok_status();
  });
}

Result<Role> Registry::authenticate(std::string_view secret) const {
  const Bytes32 presented = key_hash(secret);
  return impl_->read([&](sql::Db& db) -> Result<Role> {
    // Look-up by hash reveals nothing useful about the key; the final compare is constant-time anyway.
    auto& st = db.q("SELECT key_hash, role, revoked FROM api_keys WHERE key_hash = ?1", presented);
    if (!st.step()) return make_error("unauthorized", "unknown API key");
    const Bytes32 stored = st.b32(0);
    const auto role = parse_role(st.text(1));
    const bool revoked = st.i64(2) != 0;
    st.reset();
    if (CRYPTO_memcmp(stored.bytes.data(), presented.bytes.data(), 32) != 0 || revoked || !role) {
      return make_error("unauthorized", "unknown or revoked API key");
    }
    return *role;
  });
}

}  // namespace han::registry
