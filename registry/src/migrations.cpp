#include "migrations.h"

#include <string>

#include "postgres.h"

namespace han::registry {

namespace {

// Version 1. uint256 amounts are decimal TEXT (exact); hashes are 32-byte BLOBs; addresses 20-byte BLOBs.
constexpr const char* kV1 = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);

CREATE TABLE episodes(
  id INTEGER PRIMARY KEY,
  episode_hash BLOB NOT NULL CHECK(length(episode_hash) = 32),
  contributor_id BLOB NOT NULL CHECK(length(contributor_id) = 20),
  source TEXT NOT NULL, task TEXT NOT NULL, embodiment TEXT NOT NULL, robot_name TEXT NOT NULL,
  num_frames INTEGER NOT NULL, task_description TEXT NOT NULL, scene TEXT NOT NULL, objects TEXT NOT NULL,
  processed_path TEXT NOT NULL, processing_error TEXT NOT NULL, mp4_path TEXT NOT NULL,
  is_deleted INTEGER NOT NULL DEFAULT 0, quality_score REAL NOT NULL, submission_sig BLOB NOT NULL,
  device BLOB NOT NULL, captured_at INTEGER NOT NULL,
  survived INTEGER, tracked_s REAL, mpjpe_mm REAL, foot_skate_cm_s REAL, residual_fraction REAL,
  assist_fraction REAL, novelty REAL, band INTEGER NOT NULL, reasons TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('accepted', 'rejected')), recorded_at INTEGER NOT NULL);
CREATE UNIQUE INDEX episodes_accepted_once ON episodes(episode_hash) WHERE status = 'accepted';
CREATE INDEX episodes_by_hash ON episodes(episode_hash);

CREATE TABLE log_leaves(
  idx INTEGER PRIMARY KEY CHECK(idx >= 0),
  digest BLOB NOT NULL UNIQUE CHECK(length(digest) = 32),
  leaf_hash BLOB NOT NULL CHECK(length(leaf_hash) = 32));
CREATE TABLE log_nodes(
  level INTEGER NOT NULL, idx INTEGER NOT NULL, hash BLOB NOT NULL CHECK(length(hash) = 32),
  PRIMARY KEY(level, idx)) WITHOUT ROWID;

CREATE TABLE attestations(
  episode_hash BLOB PRIMARY KEY CHECK(length(episode_hash) = 32),
  episode_id INTEGER NOT NULL UNIQUE REFERENCES episodes(id),
  contributor BLOB NOT NULL, task_id BLOB NOT NULL, quality_bps INTEGER NOT NULL,
  survived INTEGER NOT NULL, tracked_ms INTEGER NOT NULL, mpjpe_um INTEGER NOT NULL,
  foot_skate_um_s INTEGER NOT NULL, residual_bps INTEGER NOT NULL, assist_bps INTEGER NOT NULL,
  band INTEGER NOT NULL, validator_id BLOB NOT NULL, timestamp INTEGER NOT NULL,
  digest BLOB NOT NULL UNIQUE, signatures BLOB NOT NULL,
  log_index INTEGER NOT NULL UNIQUE REFERENCES log_leaves(idx)) WITHOUT ROWID;

CREATE TABLE checkpoints(
  tree_size INTEGER PRIMARY KEY, root_hash BLOB NOT NULL, timestamp INTEGER NOT NULL,
  digest BLOB NOT NULL, signatures BLOB NOT NULL);

CREATE TABLE signing_record(
  kind TEXT NOT NULL CHECK(kind IN ('attestation', 'checkpoint')), subject BLOB NOT NULL,
  digest BLOB NOT NULL CHECK(length(digest) = 32), signatures BLOB NOT NULL, recorded_at INTEGER NOT NULL,
  PRIMARY KEY(kind, subject)) WITHOUT ROWID;

CREATE TABLE devices(
  device BLOB PRIMARY KEY CHECK(length(device) = 20), contributor BLOB NOT NULL CHECK(length(contributor) = 20),
  bound_at INTEGER NOT NULL, signature BLOB NOT NULL) WITHOUT ROWID;

CREATE TABLE chain_events(event_id TEXT PRIMARY KEY, kind TEXT NOT NULL, payload TEXT NOT NULL) WITHOUT ROWID;

CREATE TABLE ve_locks(
  owner BLOB PRIMARY KEY, amount TEXT NOT NULL, unlock_time INTEGER NOT NULL, updated_at INTEGER NOT NULL)
  WITHOUT ROWID;
CREATE TABLE ve_history(
  id INTEGER PRIMARY KEY, event_id TEXT NOT NULL UNIQUE REFERENCES chain_events(event_id),
  owner BLOB NOT NULL, op TEXT NOT NULL, at INTEGER NOT NULL, amount TEXT NOT NULL, unlock_time INTEGER NOT NULL,
  amount_after TEXT NOT NULL, unlock_after INTEGER NOT NULL);
CREATE INDEX ve_history_by_owner ON ve_history(owner, at, id);

CREATE TABLE credit_purchases(
  id INTEGER PRIMARY KEY, event_id TEXT NOT NULL UNIQUE REFERENCES chain_events(event_id),
  buyer BLOB NOT NULL, han_amount TEXT NOT NULL, price TEXT NOT NULL, credits INTEGER NOT NULL,
  epoch INTEGER NOT NULL, purchased_at INTEGER NOT NULL, burn_mode TEXT NOT NULL);
CREATE TABLE pool_routing(
  purchase_id INTEGER NOT NULL REFERENCES credit_purchases(id), pool TEXT NOT NULL, bps INTEGER NOT NULL,
  amount TEXT NOT NULL, PRIMARY KEY(purchase_id, pool)) WITHOUT ROWID;
CREATE TABLE pool_totals(pool TEXT PRIMARY KEY, total TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE contributor_totals(
  contributor BLOB PRIMARY KEY, credits_bought INTEGER NOT NULL, han_spent TEXT NOT NULL,
  han_burned TEXT NOT NULL, han_sunk TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE epoch_capacity(
  contributor BLOB NOT NULL, epoch INTEGER NOT NULL, base INTEGER NOT NULL CHECK(base >= 0),
  credits INTEGER NOT NULL CHECK(credits >= 0),
  used INTEGER NOT NULL CHECK(used >= 0), PRIMARY KEY(contributor, epoch)) WITHOUT ROWID;

CREATE TABLE eligibility(
  episode_hash BLOB PRIMARY KEY REFERENCES attestations(episode_hash),
  contributor BLOB NOT NULL, epoch INTEGER NOT NULL, quality REAL NOT NULL, band INTEGER NOT NULL,
  novelty REAL, near_duplicate INTEGER NOT NULL, ve_power TEXT NOT NULL, lock_remaining_s INTEGER NOT NULL,
  days_since_tge INTEGER NOT NULL, credits_bought INTEGER NOT NULL, han_burned_or_sunk TEXT NOT NULL,
  capacity_used INTEGER NOT NULL CHECK(capacity_used IN (0, 1)), weight REAL NOT NULL,
  reasons TEXT NOT NULL, recorded_at INTEGER NOT NULL) WITHOUT ROWID;
CREATE INDEX eligibility_by_contributor ON eligibility(contributor, epoch);

CREATE TABLE api_keys(
  key_id TEXT PRIMARY KEY, role TEXT NOT NULL CHECK(role IN ('ingest', 'indexer', 'auditor', 'admin')),
  key_hash BLOB NOT NULL UNIQUE CHECK(length(key_hash) = 32), created_at INTEGER NOT NULL,
  revoked INTEGER NOT NULL DEFAULT 0) WITHOUT ROWID;
)sql";

// Version 2: rejections once per (episodeHash, validatorId); the novelty corpus (accepted episodes'
// embeddings, float32 little-endian); signing reservations keep their (possibly empty) signatures column.
constexpr const char* kV2 = R"sql(
ALTER TABLE episodes ADD COLUMN validator_id BLOB CHECK(validator_id IS NULL OR length(validator_id) = 32);
CREATE UNIQUE INDEX episodes_rejected_once ON episodes(episode_hash, validator_id) WHERE status = 'rejected';

CREATE TABLE embeddings(
  episode_hash BLOB PRIMARY KEY REFERENCES attestations(episode_hash),
  task TEXT NOT NULL, dim INTEGER NOT NULL CHECK(dim > 0),
  vector BLOB NOT NULL CHECK(length(vector) = 4 * dim)) WITHOUT ROWID;
CREATE INDEX embeddings_by_task ON embeddings(task);
)sql";

// ---- chain (issue 8): version 3, the publisher's state and the chain indexer's cursors ----
// One publication per checkpoint tree size; every signed transaction (the first and each fee-bumped
// replacement, all with the publication's nonce) is recorded before it is sent, so a restart re-finds it.
constexpr const char* kV3Chain = R"sql(
CREATE TABLE publications(
  tree_size INTEGER PRIMARY KEY, digest BLOB NOT NULL CHECK(length(digest) = 32),
  sender BLOB NOT NULL CHECK(length(sender) = 20), nonce INTEGER NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('pending', 'mined', 'confirmed', 'reverted')),
  tx_hash BLOB, block_number INTEGER, created_at INTEGER NOT NULL, updated_at INTEGER NOT NULL,
  UNIQUE(sender, nonce));
CREATE TABLE publication_attempts(
  id INTEGER PRIMARY KEY, tx_hash BLOB NOT NULL UNIQUE CHECK(length(tx_hash) = 32),
  tree_size INTEGER NOT NULL REFERENCES publications(tree_size), raw BLOB NOT NULL,
  max_fee TEXT NOT NULL, priority_fee TEXT NOT NULL, created_at INTEGER NOT NULL);
CREATE INDEX publication_attempts_by_size ON publication_attempts(tree_size, id);
CREATE TABLE sender_nonces(sender BLOB PRIMARY KEY CHECK(length(sender) = 20), next_nonce INTEGER NOT NULL)
  WITHOUT ROWID;
CREATE TABLE chain_cursors(name TEXT PRIMARY KEY, next_block INTEGER NOT NULL) WITHOUT ROWID;
)sql";
// ---- end chain ----

// Version 4: a signing reservation keeps the message it reserved (the gateway: the attestation and its
// novelty and Q), so a retry rebuilds the same digest whatever changed since (the corpus, the clock).
constexpr const char* kV4 = R"sql(
ALTER TABLE signing_record ADD COLUMN message TEXT;
)sql";

constexpr const char* kMigrations[] = {kV1, kV2, kV3Chain, kV4};

// One schema text for both backends: PostgreSQL gets it with its type names (pg_ddl).
void apply(sql::Db& db, const char* ddl) {
  if (db.backend() == sql::Backend::postgres) {
    db.exec(sql::pg_ddl(ddl).c_str());
  } else {
    db.exec(ddl);
  }
}

Error too_new(int current) {
  return make_error("schema_too_new", "database schema " + std::to_string(current) + " is newer than " +
                                          std::to_string(kSchemaVersion) + ": use the release that wrote it");
}

}  // namespace

Status migrate(sql::Db& db) {
  static_assert(std::size(kMigrations) == kSchemaVersion);
  try {
    for (int target = 1; target <= kSchemaVersion; ++target) {
      sql::Transaction txn(db, true);  // excludes every other instance migrating at the same time
      const int current = db.schema_version();
      if (current > kSchemaVersion) return too_new(current);
      if (current >= target) continue;  // another process migrated first
      apply(db, kMigrations[target - 1]);
      db.set_schema_version(target);
      txn.commit();
    }
  } catch (const sql::DbFailure& failure) {
    return failure.error;
  }
  return ok_status();
}

Status check_schema_version(sql::Db& db) {
  try {
    const int current = db.schema_version();
    if (current > kSchemaVersion) return too_new(current);
    if (current < kSchemaVersion)
      return make_error("not_a_registry", "database schema " + std::to_string(current) + " is not a registry's " +
                                              std::to_string(kSchemaVersion));
  } catch (const sql::DbFailure& failure) {
    return failure.error;
  }
  return ok_status();
}

}  // namespace han::registry
