// Internal: the registry's connections and its transaction boundary.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "han/registry/registry.h"
#include "db.h"

namespace han::registry {

struct Registry::Impl {
  std::string path;  // a SQLite file or a PostgreSQL URI
  RegistryConfig config;
  OpenOptions options;
  std::unique_ptr<sql::Db> writer;  // null when opened read-only
  std::mutex write_mu;
  mutable std::mutex pool_mu;
  mutable std::vector<std::unique_ptr<sql::Db>> idle_readers;

  /// Runs f(db) in one write transaction: committed if f succeeds, rolled back on any error.
  template <typename F>
  auto write(F&& f) -> decltype(f(std::declval<sql::Db&>())) {
    if (!writer) return make_error("read_only", "the registry was opened read-only");
    std::lock_guard lock(write_mu);
    try {
      sql::Transaction txn(*writer, true);
      auto result = f(*writer);
      if (result.ok()) txn.commit();
      return result;
    } catch (const sql::DbFailure& failure) {
      return failure.error;
    }
  }

  /// Runs f(db) on a reader connection inside one snapshot.
  template <typename F>
  auto read(F&& f) const -> decltype(f(std::declval<sql::Db&>())) {
    auto db = acquire_reader();
    if (!db) return db.error();
    try {
      auto result = [&] {
        sql::Transaction txn(**db, false);
        auto r = f(**db);
        txn.commit();
        return r;
      }();
      release_reader(std::move(*db));
      return result;
    } catch (const sql::DbFailure& failure) {
      return failure.error;  // the connection is dropped, not reused
    }
  }

  Result<std::unique_ptr<sql::Db>> acquire_reader() const;
  void release_reader(std::unique_ptr<sql::Db> db) const;
};

}  // namespace han::registry
