#include "han/registry/integrity.h"

#include "han/registry/registry.h"
#include "integrity_checks.h"

namespace han::registry {

namespace integrity {

void Findings::fail(const std::string& check, const std::string& what) {
  constexpr int kShownPerCheck = 5;
  const int n = ++counts_[check];
  if (n <= kShownPerCheck) {
    report_.failures.push_back(check + ": " + what);
  } else if (n == kShownPerCheck + 1) {
    report_.failures.push_back(check + ": (further failures not listed)");
  }
}

// SQLite's own structure checks. PostgreSQL keeps its pages and constraints (foreign keys always on)
// itself: nothing there for a reader to re-check beyond the registry's own invariants below.
void check_storage(sql::Db& db, Findings& f) {
  if (db.backend() != sql::Backend::sqlite) return;
  auto& ic = db.q("PRAGMA integrity_check");
  while (ic.step()) {
    if (ic.text(0) != "ok") f.fail("integrity_check", ic.text(0));
  }
  auto& fk = db.q("PRAGMA foreign_key_check");
  while (fk.step()) f.fail("foreign_key_check", "row " + std::to_string(fk.i64(1)) + " of " + fk.text(0));
}

}  // namespace integrity

Result<IntegrityReport> check_integrity(const std::string& path, const std::vector<AckedAppend>& acked) {
  // The domain comes from the file itself (pinned on first open).
  auto reg = Registry::open_read_only(path);
  if (!reg) return reg.error();
  const eip712::Domain domain = (*reg)->config().domain;
  reg->reset();

  auto db = sql::open_db(path, {true, true, 5000});
  if (!db) return db.error();
  IntegrityReport report;
  integrity::Findings findings(report);
  try {
    sql::Transaction snapshot(**db, false);
    integrity::check_storage(**db, findings);
    const auto roots = integrity::check_log(**db, findings, report.log_size);
    integrity::check_checkpoints(**db, domain, roots, findings);
    integrity::check_attestations(**db, domain, findings);
    integrity::check_acked(**db, acked, findings);
    integrity::check_vehan(**db, findings);
    integrity::check_credits(**db, findings);
    snapshot.commit();
  } catch (const sql::DbFailure& failure) {
    if (failure.error.code == "db_busy") return failure.error;
    report.failures.push_back(std::string((*db)->backend() == sql::Backend::sqlite ? "sqlite: " : "postgres: ") + failure.error.code + ": " + failure.error.detail);
  }
  return report;
}

}  // namespace han::registry
