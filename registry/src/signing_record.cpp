#include "signing_record.h"

#include "codec.h"
#include "registry_impl.h"

namespace han::registry {

namespace signing {

namespace {
Error conflict() {
  return make_error("signing_conflict", "a different digest was already reserved for this subject", "digest");
}
}  // namespace

std::string_view kind_name(SigningKind kind) {
  return kind == SigningKind::attestation ? "attestation" : "checkpoint";
}

Bytes checkpoint_subject(std::uint64_t tree_size) {
  Bytes out(8);
  for (int i = 7; i >= 0; --i, tree_size >>= 8) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(tree_size);
  return out;
}

std::optional<SigningReservation> find(sql::Db& db, SigningKind kind, ByteView subject) {
  auto& st = db.q(
      "SELECT digest, recorded_at, signatures, COALESCE(message, '') FROM signing_record "
      "WHERE kind = ?1 AND subject = ?2",
      kind_name(kind), subject);
  if (!st.step()) return std::nullopt;
  SigningReservation r;
  r.digest = st.b32(0);
  r.timestamp = st.u64(1);
  r.signatures = signatures_col(st, 2);
  r.message = st.text(3);
  st.reset();
  return r;
}

Result<SigningReservation> find_or_reserve(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                           std::uint64_t timestamp, const std::string& message) {
  if (auto existing = find(db, kind, subject)) return *existing;
  // Stored as a signed 64-bit SQLite integer.
  if (timestamp > std::uint64_t{1} << 62) return make_error("invalid_timestamp", "timestamp out of range", "timestamp");
  db.q("INSERT INTO signing_record(kind, subject, digest, signatures, recorded_at, message) "
       "VALUES(?1, ?2, ?3, ?4, ?5, ?6)",
       kind_name(kind), subject, digest, Bytes{}, timestamp, message)
      .run();
  SigningReservation r;
  r.digest = digest;
  r.timestamp = timestamp;
  r.message = message;
  r.fresh = true;
  return r;
}

Result<SigningReservation> reserve(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                   std::uint64_t timestamp) {
  auto r = find_or_reserve(db, kind, subject, digest, timestamp, {});
  if (r && r->digest != digest) return conflict();
  return r;
}

Result<std::vector<Signature>> record(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                      const std::vector<Signature>& signatures) {
  auto existing = find(db, kind, subject);
  if (!existing) return make_error("not_reserved", "the digest was not reserved before signing", "digest");
  if (existing->digest != digest) return conflict();
  if (!existing->signatures.empty()) return existing->signatures;
  if (signatures.empty()) return make_error("missing_signature", "nothing to record", "signatures");
  db.q("UPDATE signing_record SET signatures = ?3 WHERE kind = ?1 AND subject = ?2", kind_name(kind), subject,
       encode_signatures(signatures))
      .run();
  return signatures;
}

}  // namespace signing

Result<SigningReservation> Registry::reserve_signing(SigningKind kind, ByteView subject, const Bytes32& digest,
                                                     std::uint64_t timestamp) {
  return impl_->write([&](sql::Db& db) { return signing::reserve(db, kind, subject, digest, timestamp); });
}

Result<SigningReservation> Registry::find_or_reserve_signing(SigningKind kind, ByteView subject,
                                                             const Bytes32& digest, std::uint64_t timestamp,
                                                             const std::string& message) {
  return impl_->write(
      [&](sql::Db& db) { return signing::find_or_reserve(db, kind, subject, digest, timestamp, message); });
}

Result<std::optional<SigningReservation>> Registry::signing_reservation(SigningKind kind, ByteView subject) const {
  return impl_->read(
      [&](sql::Db& db) -> Result<std::optional<SigningReservation>> { return signing::find(db, kind, subject); });
}

Result<std::vector<Signature>> Registry::record_signature(SigningKind kind, ByteView subject, const Bytes32& digest,
                                                          const std::vector<Signature>& signatures) {
  return impl_->write([&](sql::Db& db) { return signing::record(db, kind, subject, digest, signatures); });
}

}  // namespace han::registry
