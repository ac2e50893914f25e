// Internal: the PostgreSQL backend of the storage seam (db.h), over libpqxx.
//
// Concurrency across processes: every write transaction first takes one transaction-scoped advisory lock
// (kWriterLockSql), so writers of one registry run one at a time whichever instance they come from — the
// same single-writer rule SQLite's BEGIN IMMEDIATE gives, now across machines. Writers run at READ
// COMMITTED: each statement after the lock sees every earlier writer's commit. Readers run REPEATABLE
// READ READ ONLY: one snapshot, never blocked by the writer. See docs/postgres.md for why.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <pqxx/pqxx>

#include "db.h"

namespace han::registry::sql {

/// The advisory lock every writer of a registry holds for its transaction: ("HANR", a hash of the schema
/// the registry lives in). Advisory locks are per database already; the schema part lets registries in
/// different schemas of one database (the tests' separate registries) write without waiting for each
/// other. A hash collision only makes two schemas' writers queue together.
inline constexpr std::int32_t kWriterLockClass = 0x48414e52;
inline const std::string kWriterLockSql =
    "SELECT pg_advisory_xact_lock(" + std::to_string(kWriterLockClass) + ", hashtext(coalesce(current_schema(), '')))";

/// One statement parameter as libpq's text format (bytea as \x hex); nullopt is SQL NULL.
struct PgParam {
  std::optional<std::string> text;
};

/// `?N` placeholders as `$N` (outside quoted literals); `params` is set to the highest N.
std::string pg_placeholders(std::string_view sql, int& params);

/// The SQLite migration DDL with PostgreSQL's type names (one schema text, the same meaning in both).
std::string pg_ddl(std::string_view sqlite_ddl);

class PgDb;

class PgStmt final : public Stmt {
 public:
  PgStmt(PgDb& db, std::string name, int params) : db_(db), name_(std::move(name)), params_(params) {}

  void reset() override;
  bool step() override;
  using Stmt::bind;
  void bind(int i, std::int64_t v) override;
  void bind(int i, double v) override;
  void bind(int i, std::string_view v) override;
  void bind(int i, ByteView v) override;
  void bind(int i, std::nullopt_t) override;

  bool is_null(int col) const override { return field(col).is_null(); }
  std::int64_t i64(int col) const override;
  double f64(int col) const override;
  std::string text(int col) const override;
  Bytes blob(int col) const override;

 private:
  pqxx::field field(int col) const;
  void set(int i, std::optional<std::string> v);

  PgDb& db_;
  std::string name_;
  std::vector<PgParam> params_;
  std::optional<pqxx::result> rows_;
  std::size_t next_ = 0;  // the row step() moves to
};

class PgDb final : public Db {
 public:
  static Result<std::unique_ptr<PgDb>> open(const std::string& uri, const Options& options);
  ~PgDb() override;

  Backend backend() const override { return Backend::postgres; }
  void exec(const char* sql) override;
  void reset_all() override;
  std::int64_t changes() const override { return changes_; }
  void begin(bool write) override;
  void commit() override;
  void rollback() noexcept override;
  int schema_version() override;
  void set_schema_version(int version) override;

  /// Runs a prepared statement in the open transaction (or on its own when none is open).
  pqxx::result run_prepared(const std::string& name, const std::vector<PgParam>& params);

 protected:
  Stmt& prepare(const char* sql) override;

 private:
  explicit PgDb(std::unique_ptr<pqxx::connection> conn) : conn_(std::move(conn)) {}
  template <typename F>
  pqxx::result in_transaction(F&& f);

  std::unique_ptr<pqxx::connection> conn_;
  std::unique_ptr<pqxx::dbtransaction> txn_;
  std::unordered_map<std::string, std::unique_ptr<PgStmt>> cache_;
  std::int64_t changes_ = 0;
};

}  // namespace han::registry::sql
