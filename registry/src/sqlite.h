// Internal: a thin RAII wrapper over sqlite3 (connection, cached statements, transactions).
//
// SQLite failures (I/O, busy beyond the bound, constraint violations) throw DbFailure, which never leaves
// registry/: the transaction boundary in registry_impl.h turns it into a han::Error. Domain errors are
// returned as han::Result as everywhere else.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include <sqlite3.h>

#include "han/eip712/bytes.h"
#include "han/eip712/result.h"

namespace han::registry::sql {

/// Thrown by the wrapper only; caught at the transaction boundary.
struct DbFailure {
  Error error;
};

/// Maps a SQLite result code to a stable error: db_busy, db_constraint, db_full, db_error.
Error sqlite_error(int rc, std::string_view what, sqlite3* db);

/// A prepared statement. Bind with 1-based indices; step() returns true while there is a row.
class Stmt {
 public:
  Stmt(sqlite3* db, sqlite3_stmt* st) : db_(db), st_(st) {}
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt() { sqlite3_finalize(st_); }

  void reset();
  bool step();
  /// Steps once and requires that the statement finished (no row).
  void run() {
    while (step()) {
    }
  }

  void bind(int i, std::int64_t v);
  void bind(int i, std::uint64_t v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, int v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, unsigned v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, bool v) { bind(i, static_cast<std::int64_t>(v ? 1 : 0)); }
  void bind(int i, double v);
  void bind(int i, std::string_view v);
  void bind(int i, const std::string& v) { bind(i, std::string_view(v)); }
  void bind(int i, const char* v) { bind(i, std::string_view(v)); }
  void bind(int i, ByteView v);
  void bind(int i, const Bytes& v) { bind(i, ByteView(v)); }
  void bind(int i, const Bytes32& v) { bind(i, v.view()); }
  void bind(int i, const Address& v) { bind(i, v.view()); }
  void bind(int i, std::nullopt_t);
  template <typename T>
  void bind(int i, const std::optional<T>& v) {
    if (v) {
      bind(i, *v);
    } else {
      bind(i, std::nullopt);
    }
  }

  bool is_null(int col) const { return sqlite3_column_type(st_, col) == SQLITE_NULL; }
  std::int64_t i64(int col) const { return sqlite3_column_int64(st_, col); }
  std::uint64_t u64(int col) const { return static_cast<std::uint64_t>(i64(col)); }
  double f64(int col) const { return sqlite3_column_double(st_, col); }
  std::string text(int col) const;
  Bytes blob(int col) const;
  /// A 32-byte blob column; throws DbFailure (db_corrupt) on any other length.
  Bytes32 b32(int col) const;
  Address addr(int col) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* st_;
};

/// One connection. Not thread-safe: one thread at a time (the registry hands connections out).
class Db {
 public:
  struct Options {
    bool read_only = false;
    bool durable = true;  ///< synchronous=FULL (else OFF; benchmark databases only)
    int busy_timeout_ms = 5000;
  };
  static Result<std::unique_ptr<Db>> open(const std::string& path, const Options& options);
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  ~Db();

  void exec(const char* sql);
  /// A cached statement for `sql`, reset, with `args` bound to ?1, ?2, … . Do not nest the same SQL.
  template <typename... Args>
  Stmt& q(const char* sql, const Args&... args) {
    Stmt& st = prepare(sql);
    int i = 0;
    (st.bind(++i, args), ...);
    return st;
  }
  /// Resets every cached statement so none keeps a read snapshot past the transaction.
  void reset_all();
  std::int64_t changes() const { return sqlite3_changes64(db_); }
  std::int64_t last_rowid() const { return sqlite3_last_insert_rowid(db_); }
  sqlite3* raw() const { return db_; }

 private:
  explicit Db(sqlite3* db) : db_(db) {}
  Stmt& prepare(const char* sql);
  sqlite3* db_;
  std::unordered_map<std::string, std::unique_ptr<Stmt>> cache_;
};

/// BEGIN IMMEDIATE (writer) or BEGIN (reader snapshot); rolls back unless commit() succeeded.
class Transaction {
 public:
  Transaction(Db& db, bool write);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  void commit();

 private:
  Db& db_;
  bool open_ = false;
};

}  // namespace han::registry::sql
