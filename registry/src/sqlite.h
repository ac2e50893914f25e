// Internal: the SQLite backend of the storage seam (db.h), a thin RAII wrapper over sqlite3.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include <sqlite3.h>

#include "db.h"

namespace han::registry::sql {

/// Maps a SQLite result code to a stable error: db_busy, db_constraint, db_full, db_corrupt, db_error.
Error sqlite_error(int rc, std::string_view what, sqlite3* db);

class SqliteStmt final : public Stmt {
 public:
  SqliteStmt(sqlite3* db, sqlite3_stmt* st) : db_(db), st_(st) {}
  ~SqliteStmt() override { sqlite3_finalize(st_); }

  void reset() override;
  bool step() override;
  using Stmt::bind;
  void bind(int i, std::int64_t v) override;
  void bind(int i, double v) override;
  void bind(int i, std::string_view v) override;
  void bind(int i, ByteView v) override;
  void bind(int i, std::nullopt_t) override;

  bool is_null(int col) const override { return sqlite3_column_type(st_, col) == SQLITE_NULL; }
  std::int64_t i64(int col) const override { return sqlite3_column_int64(st_, col); }
  double f64(int col) const override { return sqlite3_column_double(st_, col); }
  std::string text(int col) const override;
  Bytes blob(int col) const override;

 private:
  sqlite3* db_;
  sqlite3_stmt* st_;
};

/// One SQLite connection (WAL; writers take BEGIN IMMEDIATE, so one writer at a time across processes).
class SqliteDb final : public Db {
 public:
  static Result<std::unique_ptr<SqliteDb>> open(const std::string& path, const Options& options);
  ~SqliteDb() override;

  Backend backend() const override { return Backend::sqlite; }
  void exec(const char* sql) override;
  void reset_all() override;
  std::int64_t changes() const override { return sqlite3_changes64(db_); }
  void begin(bool write) override;
  void commit() override;
  void rollback() noexcept override;
  int schema_version() override;
  void set_schema_version(int version) override;

 protected:
  Stmt& prepare(const char* sql) override;

 private:
  explicit SqliteDb(sqlite3* db) : db_(db) {}
  sqlite3* db_;
  std::unordered_map<std::string, std::unique_ptr<SqliteStmt>> cache_;
};

}  // namespace han::registry::sql
