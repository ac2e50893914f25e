#include "vehan_ledger.h"

#include "chain_events.h"
#include "codec.h"
#include "registry_impl.h"
#include "vehan_rules.h"

namespace han::registry {

namespace vehan {

VeLock lock_at(sql::Db& db, const Address& owner, std::uint64_t t) {
  auto& st = db.q(
      "SELECT amount_after, unlock_after FROM ve_history WHERE owner = ?1 AND at <= ?2 "
      "ORDER BY at DESC, id DESC LIMIT 1",
      owner, t);
  if (!st.step()) return {};
  VeLock lock{u256_col(st, 0), st.u64(1)};
  st.reset();
  return lock;
}

VeLock current_lock(sql::Db& db, const Address& owner) {
  auto& st = db.q("SELECT amount, unlock_time FROM ve_locks WHERE owner = ?1", owner);
  if (!st.step()) return {};
  VeLock lock{u256_col(st, 0), st.u64(1)};
  st.reset();
  return lock;
}

namespace {
std::string payload(const VeEvent& e) {
  return std::string(op_name(e.op)) + "|" + e.owner.checksummed() + "|" + to_decimal(e.amount) + "|" +
         std::to_string(e.unlock_time) + "|" + std::to_string(e.at);
}

// History is derived in time order, so an event older than the owner's latest one is refused.
bool out_of_order(sql::Db& db, const VeEvent& e) {
  auto& st = db.q("SELECT MAX(at) FROM ve_history WHERE owner = ?1", e.owner);
  st.step();
  const bool late = !st.is_null(0) && st.u64(0) > e.at;
  st.reset();
  return late;
}
}  // namespace

}  // namespace vehan

Status Registry::apply_ve_event(const VeEvent& e) {
  return impl_->write([&](sql::Db& db) -> Status {
    auto seen = chain_events::claim_id(db, e.event_id, "vehan", vehan::payload(e));
    if (!seen) return seen.error();
    if (*seen) return ok_status();
    if (vehan::out_of_order(db, e)) return make_error("out_of_order", "event predates the owner's last event", "at");
    auto next = vehan::apply(vehan::current_lock(db, e.owner), e);
    if (!next) return next.error();
    db.q("INSERT INTO ve_locks(owner, amount, unlock_time, updated_at) VALUES(?1, ?2, ?3, ?4) "
         "ON CONFLICT(owner) DO UPDATE SET amount = ?2, unlock_time = ?3, updated_at = ?4",
         e.owner, to_decimal(next->amount), next->unlock_time, e.at)
        .run();
    db.q("INSERT INTO ve_history(event_id, owner, op, at, amount, unlock_time, amount_after, unlock_after) "
         "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
         e.event_id, e.owner, vehan::op_name(e.op), e.at, to_decimal(e.amount), e.unlock_time,
         to_decimal(next->amount), next->unlock_time)
        .run();
    return ok_status();
  });
}

Result<VeLock> Registry::ve_lock(const Address& owner) const {
  return impl_->read([&](sql::Db& db) -> Result<VeLock> { return vehan::current_lock(db, owner); });
}

Result<uint256> Registry::ve_power(const Address& owner, std::uint64_t t) const {
  return impl_->read([&](sql::Db& db) -> Result<uint256> { return vehan::power(vehan::lock_at(db, owner, t), t); });
}

}  // namespace han::registry
