// Internal: the veHAN lock rules of SPEC §6.1 (Curve VotingEscrow), as pure functions.
#pragma once

#include "han/registry/records.h"

namespace han::registry::vehan {

/// amount · (unlock − t) / MAXTIME, exact (512-bit intermediate), 0 at or after unlock.
uint256 power(const VeLock& lock, std::uint64_t t);
/// The lock after `event`, or the rule it breaks (zero_amount, lock_exists, no_lock, lock_expired,
/// unlock_in_past, unlock_too_far, unlock_not_later, lock_not_expired, amount_overflow).
Result<VeLock> apply(const VeLock& current, const VeEvent& event);
std::string_view op_name(VeEvent::Op op);

}  // namespace han::registry::vehan
