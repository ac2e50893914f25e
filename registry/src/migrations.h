// Internal: versioned schema migrations (PRAGMA user_version), each applied in its own transaction.
#pragma once

#include "sqlite.h"

namespace han::registry {

inline constexpr int kSchemaVersion = 3;

/// Brings the schema to kSchemaVersion. Refuses (`schema_too_new`) a database from a newer release.
Status migrate(sql::Db& db);

/// For readers that must not migrate: `schema_too_new` for a newer release's database, `not_a_registry`
/// for an older or empty one.
Status check_schema_version(sql::Db& db);

}  // namespace han::registry
