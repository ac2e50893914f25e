// Internal: the veHAN ledger tables (current locks and the history they are derived from).
#pragma once

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::vehan {

/// The lock as it stood at time t (after every event at or before t).
VeLock lock_at(sql::Db& db, const Address& owner, std::uint64_t t);
VeLock current_lock(sql::Db& db, const Address& owner);

}  // namespace han::registry::vehan
