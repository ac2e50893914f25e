#include "sqlite.h"

#include <unistd.h>

#include <string>

namespace han::registry::sql {

Error sqlite_error(int rc, std::string_view what, sqlite3* db) {
  const int primary = rc & 0xff;
  std::string detail = std::string(what) + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) return make_error("db_busy", detail);
  if (primary == SQLITE_CONSTRAINT) return make_error("db_constraint", detail);
  if (primary == SQLITE_FULL) return make_error("db_full", detail);
  if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB) return make_error("db_corrupt", detail);
  return make_error("db_error", detail);
}

namespace {
[[noreturn]] void fail(int rc, std::string_view what, sqlite3* db) { throw DbFailure{sqlite_error(rc, what, db)}; }
void check_bind(int rc, sqlite3* db) {
  if (rc != SQLITE_OK) fail(rc, "bind", db);
}
}  // namespace

void SqliteStmt::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

bool SqliteStmt::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // Read the message before reset clears it.
  Error e = sqlite_error(rc, sqlite3_sql(st_), db_);
  sqlite3_reset(st_);
  throw DbFailure{std::move(e)};
}

void SqliteStmt::bind(int i, std::int64_t v) { check_bind(sqlite3_bind_int64(st_, i, v), db_); }
void SqliteStmt::bind(int i, double v) { check_bind(sqlite3_bind_double(st_, i, v), db_); }
void SqliteStmt::bind(int i, std::string_view v) {
  check_bind(sqlite3_bind_text64(st_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8), db_);
}
void SqliteStmt::bind(int i, ByteView v) {
  // A zero-length blob must still be a blob, not NULL: pass a non-null pointer.
  static const std::uint8_t kEmpty = 0;
  check_bind(sqlite3_bind_blob64(st_, i, v.empty() ? &kEmpty : v.data(), v.size(), SQLITE_TRANSIENT), db_);
}
void SqliteStmt::bind(int i, std::nullopt_t) { check_bind(sqlite3_bind_null(st_, i), db_); }

std::string SqliteStmt::text(int col) const {
  const auto* p = sqlite3_column_text(st_, col);
  const int n = sqlite3_column_bytes(st_, col);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)) : std::string();
}

Bytes SqliteStmt::blob(int col) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st_, col));
  const int n = sqlite3_column_bytes(st_, col);
  return p ? Bytes(p, p + n) : Bytes();
}

namespace {

// `file:` URI for a path: percent-encode what a URI gives meaning to.
std::string file_uri(const std::string& path, const char* query) {
  std::string out = "file:";
  for (unsigned char c : path) {
    if (c == '%' || c == '?' || c == '#' || c < 0x20 || c >= 0x7f) {
      static const char* kHex = "0123456789ABCDEF";
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "?" + query;
}

Result<sqlite3*> open_raw(const std::string& name, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &raw, flags, nullptr);
  if (rc == SQLITE_OK) return raw;
  Error e = sqlite_error(rc, "open", raw);
  sqlite3_close(raw);
  return e;
}

// A read-only open reads the schema once so that failing to reach the file shows here, not on first use.
bool readable(sqlite3* raw) { return sqlite3_exec(raw, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) == SQLITE_OK; }

// A WAL database read in a read-only place (a mounted backup, an auditor's copy) cannot get the -shm file
// that WAL readers need. When there is no -wal file either, no connection has the database open and every
// commit is in the main file, so it can be read as immutable (no locks, no -shm). With a -wal file present,
// immutable would ignore its commits: then the error stands.
Result<sqlite3*> open_read_only_raw(const std::string& path) {
  constexpr int kFlags = SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_URI;
  auto raw = open_raw(file_uri(path, "mode=ro"), kFlags);
  if (!raw || readable(*raw)) return raw;
  Error e = sqlite_error(sqlite3_errcode(*raw), "open", *raw);
  sqlite3_close(*raw);
  if (::access((path + "-wal").c_str(), F_OK) == 0 || ::access(path.c_str(), R_OK) != 0) return e;
  auto immutable = open_raw(file_uri(path, "immutable=1"), kFlags);
  if (!immutable || readable(*immutable)) return immutable;
  e = sqlite_error(sqlite3_errcode(*immutable), "open", *immutable);
  sqlite3_close(*immutable);
  return e;
}

}  // namespace

Result<std::unique_ptr<SqliteDb>> SqliteDb::open(const std::string& path, const Options& options) {
  auto opened = options.read_only ? open_read_only_raw(path)
                                  : open_raw(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX);
  if (!opened) {
    Error e = opened.error();
    e.detail = "open " + path + ": " + e.detail;
    return e;
  }
  sqlite3* raw = *opened;
  std::unique_ptr<SqliteDb> db(new SqliteDb(raw));
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, options.busy_timeout_ms);
  try {
    if (!options.read_only) db->exec("PRAGMA journal_mode=WAL");
    // Not durable is for building benchmark databases only: no fsync at all, so a crash may lose commits.
    db->exec(options.durable ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=OFF");
    db->exec("PRAGMA cache_size=-32768");  // 32 MiB: the upper tree levels stay hot
    db->exec("PRAGMA foreign_keys=ON");
  } catch (const DbFailure& f) {
    return f.error;
  }
  return db;
}

SqliteDb::~SqliteDb() {
  cache_.clear();  // statements must be finalised before the connection closes
  sqlite3_close(db_);
}

void SqliteDb::exec(const char* sql) {
  char* msg = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &msg);
  sqlite3_free(msg);
  if (rc != SQLITE_OK) fail(rc, sql, db_);
}

Stmt& SqliteDb::prepare(const char* sql) {
  auto it = cache_.find(sql);
  if (it == cache_.end()) {
    sqlite3_stmt* st = nullptr;
    const int rc = sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &st, nullptr);
    if (rc != SQLITE_OK) fail(rc, sql, db_);
    it = cache_.emplace(sql, std::make_unique<SqliteStmt>(db_, st)).first;
  }
  it->second->reset();
  return *it->second;
}

void SqliteDb::reset_all() {
  for (auto& [sql, st] : cache_) st->reset();
}

void SqliteDb::begin(bool write) { exec(write ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED"); }

void SqliteDb::commit() {
  reset_all();
  exec("COMMIT");
}

void SqliteDb::rollback() noexcept {
  reset_all();
  // A failed rollback leaves nothing to do: SQLite rolls back on close or next open.
  sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

int SqliteDb::schema_version() {
  auto& st = q("PRAGMA user_version");
  st.step();
  const int v = static_cast<int>(st.i64(0));
  st.reset();
  return v;
}

void SqliteDb::set_schema_version(int version) {
  exec(("PRAGMA user_version = " + std::to_string(version)).c_str());
}

}  // namespace han::registry::sql
