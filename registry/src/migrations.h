// Internal: versioned schema migrations (SQLite: PRAGMA user_version; PostgreSQL: the registry_schema
// table), each applied in its own write transaction. One schema text serves both backends.
#pragma once

#include "db.h"

namespace han::registry {

inline constexpr int kSchemaVersion = 4;

/// Brings the schema to kSchemaVersion. Refuses (`schema_too_new`) a database from a newer release.
Status migrate(sql::Db& db);

/// For readers that must not migrate: `schema_too_new` for a newer release's database, `not_a_registry`
/// for an older or empty one.
Status check_schema_version(sql::Db& db);

}  // namespace han::registry
