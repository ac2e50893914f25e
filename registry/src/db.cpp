#include "db.h"

#include "postgres.h"
#include "sqlite.h"

namespace han::registry::sql {

bool is_postgres_uri(std::string_view location) {
  return location.starts_with("postgresql://") || location.starts_with("postgres://");
}

Bytes32 Stmt::b32(int col) const {
  const Bytes b = blob(col);
  if (b.size() != 32) throw DbFailure{make_error("db_corrupt", "stored hash is not 32 bytes")};
  return Bytes32::from_span(b);
}

Address Stmt::addr(int col) const {
  const Bytes b = blob(col);
  if (b.size() != 20) throw DbFailure{make_error("db_corrupt", "stored address is not 20 bytes")};
  return Address::from_span(b);
}

std::int64_t inserted_id(Stmt& st) {
  if (!st.step()) throw DbFailure{make_error("db_error", "INSERT returned no id")};
  const std::int64_t id = st.i64(0);
  st.run();
  return id;
}

Result<std::unique_ptr<Db>> open_db(const std::string& location, const Db::Options& options) {
  if (is_postgres_uri(location)) {
    auto db = PgDb::open(location, options);
    if (!db) return db.error();
    return std::unique_ptr<Db>(std::move(*db));
  }
  auto db = SqliteDb::open(location, options);
  if (!db) return db.error();
  return std::unique_ptr<Db>(std::move(*db));
}

}  // namespace han::registry::sql
