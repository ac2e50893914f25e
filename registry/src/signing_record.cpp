#include "signing_record.h"

#include <chrono>

#include "codec.h"
#include "registry_impl.h"

namespace han::registry {

namespace signing {

std::string_view kind_name(SigningKind kind) {
  return kind == SigningKind::attestation ? "attestation" : "checkpoint";
}

Bytes checkpoint_subject(std::uint64_t tree_size) {
  Bytes out(8);
  for (int i = 7; i >= 0; --i, tree_size >>= 8) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(tree_size);
  return out;
}

Result<std::vector<Signature>> record(sql::Db& db, SigningKind kind, ByteView subject, const Bytes32& digest,
                                      const std::vector<Signature>& signatures, std::uint64_t now) {
  auto& st = db.q("SELECT digest, signatures FROM signing_record WHERE kind = ?1 AND subject = ?2",
                  kind_name(kind), subject);
  if (st.step()) {
    const Bytes32 stored = st.b32(0);
    auto sigs = signatures_col(st, 1);
    st.reset();
    if (stored != digest) {
      return make_error("signing_conflict", "a different digest was already signed for this subject", "digest");
    }
    return sigs;
  }
  if (signatures.empty()) return make_error("missing_signature", "nothing to record", "signatures");
  db.q("INSERT INTO signing_record(kind, subject, digest, signatures, recorded_at) VALUES(?1, ?2, ?3, ?4, ?5)",
       kind_name(kind), subject, digest, encode_signatures(signatures), now)
      .run();
  return signatures;
}

}  // namespace signing

Result<std::vector<Signature>> Registry::record_signature(SigningKind kind, ByteView subject, const Bytes32& digest,
                                                          const std::vector<Signature>& signatures) {
  const auto now = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  return impl_->write([&](sql::Db& db) { return signing::record(db, kind, subject, digest, signatures, now); });
}

}  // namespace han::registry
