// Integrity: one attestation, leaf, signing record and eligibility record per accepted episode.
#include "episodes.h"
#include "integrity_checks.h"

namespace han::registry::integrity {

namespace {

std::int64_t count(sql::Db& db, const char* sql) {
  auto& st = db.q(sql);
  st.step();
  const std::int64_t n = st.i64(0);
  st.reset();
  return n;
}

void check_counts(sql::Db& db, Findings& f) {
  const std::int64_t attestations = count(db, "SELECT COUNT(*) FROM attestations");
  const std::int64_t leaves = count(db, "SELECT COUNT(*) FROM log_leaves");
  const std::int64_t accepted = count(db, "SELECT COUNT(*) FROM episodes WHERE status = 'accepted'");
  const std::int64_t eligible = count(db, "SELECT COUNT(*) FROM eligibility");
  const std::int64_t records = count(db, "SELECT COUNT(*) FROM signing_record WHERE kind = 'attestation' AND length(signatures) > 0");
  const auto n = std::to_string(attestations);
  if (leaves != attestations) f.fail("counts", std::to_string(leaves) + " log leaves for " + n + " attestations");
  if (accepted != attestations) f.fail("counts", std::to_string(accepted) + " accepted episodes for " + n + " attestations");
  if (eligible != attestations) f.fail("counts", std::to_string(eligible) + " eligibility records for " + n + " attestations");
  if (records != attestations) f.fail("counts", std::to_string(records) + " attestation signing records for " + n + " attestations");
}

}  // namespace

void check_attestations(sql::Db& db, const eip712::Domain& domain, Findings& f) {
  check_counts(db, f);
  static const std::string q = std::string("SELECT ") + episodes::kAttestationFields +
                               ", l.digest, e.episode_hash, e.status, sr.digest, el.contributor "
                               "FROM attestations a LEFT JOIN log_leaves l ON l.idx = a.log_index "
                               "LEFT JOIN episodes e ON e.id = a.episode_id "
                               "LEFT JOIN signing_record sr ON sr.kind = 'attestation' AND sr.subject = a.episode_hash "
                               "LEFT JOIN eligibility el ON el.episode_hash = a.episode_hash";
  auto& st = db.q(q.c_str());
  while (st.step()) {
    const StoredAttestation s = episodes::attestation_row(st);
    const std::string name = "attestation " + s.attestation.episode_hash.hex();
    const Bytes32 digest = eip712::digest(s.attestation, domain);
    if (digest != s.digest) f.fail(name, "stored digest differs from the digest of its fields");
    if (st.is_null(16) || st.b32(16) != s.digest) f.fail(name, "log leaf " + std::to_string(s.log_index) + " does not hold it");
    if (st.is_null(17) || st.b32(17) != s.attestation.episode_hash || st.text(18) != "accepted") {
      f.fail(name, "episode row missing or not accepted");
    }
    if (st.is_null(19) || st.b32(19) != s.digest) f.fail(name, "signing record missing or different");
    if (st.is_null(20) || st.addr(20) != s.attestation.contributor) f.fail(name, "eligibility record missing");
    if (s.signatures.empty()) f.fail(name, "no signature");
    for (const auto& sig : s.signatures) {
      if (!recover_signer(digest, sig)) f.fail(name, "signature does not recover");
    }
  }
}

void check_acked(sql::Db& db, const std::vector<AckedAppend>& acked, Findings& f) {
  for (const auto& a : acked) {
    const std::string name = "acked append " + std::to_string(a.log_index);
    auto& st = db.q(
        "SELECT (SELECT COUNT(*) FROM episodes WHERE episode_hash = ?1 AND status = 'accepted'), "
        "(SELECT COUNT(*) FROM attestations WHERE episode_hash = ?1 AND log_index = ?2), "
        "(SELECT COUNT(*) FROM log_leaves l JOIN attestations t ON t.digest = l.digest WHERE t.episode_hash = ?1)",
        a.episode_hash, a.log_index);
    st.step();
    if (st.i64(0) != 1) f.fail(name, "accepted " + std::to_string(st.i64(0)) + " times, expected once");
    if (st.i64(1) != 1) f.fail(name, "attestation not at the acknowledged log index");
    if (st.i64(2) != 1) f.fail(name, "log holds it " + std::to_string(st.i64(2)) + " times, expected once");
    st.reset();
  }
}

}  // namespace han::registry::integrity
