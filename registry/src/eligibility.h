// Internal: eligibility records (SPEC §6.3), future reward weight only.
#pragma once

#include "han/registry/records.h"
#include "db.h"

namespace han::registry::eligibility {

void insert(sql::Db& db, const EligibilityRecord& r, const std::vector<std::string>& reasons);
std::vector<EligibilityRecord> for_contributor(sql::Db& db, const Address& contributor);
std::optional<EligibilityRecord> for_episode(sql::Db& db, const Bytes32& episode_hash);

}  // namespace han::registry::eligibility
