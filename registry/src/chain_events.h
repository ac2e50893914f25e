// Internal: idempotence of indexer-mirrored chain events by their event id.
#pragma once

#include <string>

#include "db.h"

namespace han::registry::chain_events {

/// true when `event_id` was applied before with the same payload (a replay: do nothing);
/// `event_id_conflict` when it was applied with a different one; false when new (and now recorded).
Result<bool> claim_id(sql::Db& db, const std::string& event_id, std::string_view kind, const std::string& payload);

}  // namespace han::registry::chain_events
