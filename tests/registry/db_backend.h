// The registry tests run twice under CTest: on SQLite files and on a real PostgreSQL server started by
// pg_server.sh (when HAN_PG_STATE_DIR is set; the server's URI is in HAN_PG_STATE_DIR/uri). These helpers give a
// test its database location and the few raw operations the tests need (tampering, holding the write
// lock from outside), for either backend. A missing server throws: the test fails, it never skips.
#pragma once

#include <cstdlib>
#include <fstream>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string>

#include <pqxx/pqxx>
#include <sqlite3.h>

#include "han/eip712/hash.h"
#include "registry_fixture.h"

namespace han::registry::testing {

inline bool on_postgres() { return std::getenv("HAN_PG_STATE_DIR") != nullptr; }

/// The test server's database URI (throws when the server was not started).
inline std::string pg_server_uri() {
  const char* state = std::getenv("HAN_PG_STATE_DIR");
  std::ifstream in(std::string(state ? state : "") + "/uri");
  std::string uri;
  if (!state || !std::getline(in, uri) || uri.empty()) {
    throw std::runtime_error("HAN_PG_STATE_DIR holds no test server URI (pg_server.sh start failed?)");
  }
  return uri;
}

/// One schema per (folder, name): a test's databases are as separate as its SQLite files would be.
inline std::string pg_location(const std::string& key) {
  const std::string schema = "t" + keccak256(key).hex().substr(2, 16);
  const std::string uri = pg_server_uri();
  pqxx::connection c(uri);
  pqxx::nontransaction t(c);
  t.exec("SET client_min_messages = warning; CREATE SCHEMA IF NOT EXISTS " + schema);
  return uri + "&options=-csearch_path%3D" + schema;
}

/// The registry database `name` of `dir` on the backend under test (a file, or a PostgreSQL schema).
inline std::string db_in(const TempDir& dir, const std::string& name) {
  return on_postgres() ? pg_location(dir.file(name)) : dir.file(name);
}

/// Runs SQL without parameters directly on the database (no registry in between).
inline void exec_raw(const std::string& location, const std::string& sql) {
  if (location.starts_with("postgresql://")) {
    // Foreign keys off like a careless operator would; SQLite's zeroblob(32) as PostgreSQL writes it.
    const std::string pg_sql = std::regex_replace(sql, std::regex(R"(zeroblob\((\d+)\))"), "decode(repeat('00', $1), 'hex')");
    pqxx::connection c(location);
    pqxx::nontransaction t(c);
    t.exec("SET session_replication_role = replica; " + pg_sql);
    return;
  }
  sqlite3* db = nullptr;
  sqlite3_open(location.c_str(), &db);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, ("PRAGMA foreign_keys = OFF; " + sql).c_str(), nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  if (rc != SQLITE_OK) throw std::runtime_error("sqlite: " + msg);
}

/// Marks the database as written by schema `version` (as a newer release would).
inline void set_schema_version_raw(const std::string& location, int version) {
  exec_raw(location, location.starts_with("postgresql://")
                         ? "UPDATE registry_schema SET version = " + std::to_string(version)
                         : "PRAGMA user_version = " + std::to_string(version));
}

/// Another process's writer: holds the database's write lock until destroyed.
class ForeignWriter {
 public:
  explicit ForeignWriter(const std::string& location) {
    if (location.starts_with("postgresql://")) {
      pg_ = std::make_unique<pqxx::connection>(location);
      // The registry's writer lock (registry/src/postgres.h), held at session level until destroyed.
      pqxx::nontransaction(*pg_).exec("SELECT pg_advisory_lock(" + std::to_string(0x48414e52) + ", hashtext(coalesce(current_schema(), '')))");
    } else {
      sqlite3_open(location.c_str(), &lite_);
      if (sqlite3_exec(lite_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) {
        throw std::runtime_error("could not take the SQLite write lock");
      }
    }
  }
  ~ForeignWriter() {
    if (lite_) {
      sqlite3_exec(lite_, "ROLLBACK", nullptr, nullptr, nullptr);
      sqlite3_close(lite_);
    }
  }

 private:
  std::unique_ptr<pqxx::connection> pg_;
  sqlite3* lite_ = nullptr;
};

}  // namespace han::registry::testing
