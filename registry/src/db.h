// Internal: the storage seam. The per-concern code (log_store, ledgers, signing record, …) talks to a Db
// through cached statements with ?1, ?2, … placeholders and portable SQL; sqlite.cpp and postgres.cpp are
// the two backends behind it.
//
// Storage failures (I/O, busy beyond the bound, constraint violations, a lost server) throw DbFailure,
// which never leaves registry/: the transaction boundary in registry_impl.h turns it into a han::Error.
// Domain errors are returned as han::Result as everywhere else.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "han/eip712/bytes.h"
#include "han/eip712/result.h"

namespace han::registry::sql {

/// Thrown by the backends only; caught at the transaction boundary.
struct DbFailure {
  Error error;
};

enum class Backend { sqlite, postgres };

/// A `postgresql://` or `postgres://` libpq connection URI names a PostgreSQL database; anything else is
/// a SQLite file path.
bool is_postgres_uri(std::string_view location);

/// A prepared statement. Bind with 1-based indices; step() returns true while there is a row.
class Stmt {
 public:
  Stmt() = default;
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  virtual ~Stmt() = default;

  /// Clears the bindings and any pending rows (a read keeps no snapshot open).
  virtual void reset() = 0;
  virtual bool step() = 0;
  /// Steps until the statement finished.
  void run() {
    while (step()) {
    }
  }

  virtual void bind(int i, std::int64_t v) = 0;
  virtual void bind(int i, double v) = 0;
  virtual void bind(int i, std::string_view v) = 0;
  virtual void bind(int i, ByteView v) = 0;
  virtual void bind(int i, std::nullopt_t) = 0;
  void bind(int i, std::uint64_t v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, int v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, unsigned v) { bind(i, static_cast<std::int64_t>(v)); }
  void bind(int i, bool v) { bind(i, static_cast<std::int64_t>(v ? 1 : 0)); }
  void bind(int i, const std::string& v) { bind(i, std::string_view(v)); }
  void bind(int i, const char* v) { bind(i, std::string_view(v)); }
  void bind(int i, const Bytes& v) { bind(i, ByteView(v)); }
  void bind(int i, const Bytes32& v) { bind(i, v.view()); }
  void bind(int i, const Address& v) { bind(i, v.view()); }
  template <typename T>
  void bind(int i, const std::optional<T>& v) {
    if (v) {
      bind(i, *v);
    } else {
      bind(i, std::nullopt);
    }
  }

  virtual bool is_null(int col) const = 0;
  virtual std::int64_t i64(int col) const = 0;
  std::uint64_t u64(int col) const { return static_cast<std::uint64_t>(i64(col)); }
  virtual double f64(int col) const = 0;
  virtual std::string text(int col) const = 0;
  virtual Bytes blob(int col) const = 0;
  /// A 32-byte blob column; throws DbFailure (db_corrupt) on any other length.
  Bytes32 b32(int col) const;
  Address addr(int col) const;
};

/// One connection. Not thread-safe: one thread at a time (the registry hands connections out).
class Db {
 public:
  struct Options {
    bool read_only = false;
    bool durable = true;  ///< commits reach the disk before they return (else benchmark databases only)
    int busy_timeout_ms = 5000;
  };
  Db() = default;
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  virtual ~Db() = default;

  virtual Backend backend() const = 0;
  /// Runs SQL without parameters (may hold several statements).
  virtual void exec(const char* sql) = 0;
  /// A cached statement for `sql`, reset, with `args` bound to ?1, ?2, … . Do not nest the same SQL.
  template <typename... Args>
  Stmt& q(const char* sql, const Args&... args) {
    Stmt& st = prepare(sql);
    int i = 0;
    (st.bind(++i, args), ...);
    return st;
  }
  /// Resets every cached statement so none keeps a read snapshot past the transaction.
  virtual void reset_all() = 0;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  virtual std::int64_t changes() const = 0;

  /// A write transaction excludes every other writer of the database, in this process or any other,
  /// until it ends; a read transaction sees one snapshot.
  virtual void begin(bool write) = 0;
  virtual void commit() = 0;
  /// Never throws: a failed rollback leaves the backend to roll back on its own.
  virtual void rollback() noexcept = 0;

  /// The applied migration (0 for an empty database).
  virtual int schema_version() = 0;
  /// Inside a write transaction: records that migration `version` is applied.
  virtual void set_schema_version(int version) = 0;

 protected:
  virtual Stmt& prepare(const char* sql) = 0;
};

/// The id an `INSERT … RETURNING id` statement assigned (steps it to the end).
std::int64_t inserted_id(Stmt& st);

/// Opens `location`: a PostgreSQL connection URI or a SQLite file path (see is_postgres_uri).
Result<std::unique_ptr<Db>> open_db(const std::string& location, const Db::Options& options);

/// BEGIN (writer: exclusive; reader: snapshot); rolls back unless commit() succeeded.
class Transaction {
 public:
  Transaction(Db& db, bool write) : db_(db) {
    db_.begin(write);
    open_ = true;
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction() {
    if (open_) db_.rollback();
  }
  void commit() {
    db_.commit();
    open_ = false;
  }

 private:
  Db& db_;
  bool open_ = false;
};

}  // namespace han::registry::sql
