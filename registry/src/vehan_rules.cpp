#include "vehan_rules.h"

#include "codec.h"

namespace han::registry::vehan {

namespace {
using boost::multiprecision::uint512_t;

std::uint64_t round_to_week(std::uint64_t t) { return t / kWeek * kWeek; }

Result<VeLock> create(const VeLock& cur, const VeEvent& e) {
  if (e.amount == 0) return make_error("zero_amount", "lock amount must be positive", "amount");
  if (cur.amount != 0) return make_error("lock_exists", "withdraw the old lock first", "owner");
  const std::uint64_t unlock = round_to_week(e.unlock_time);
  if (unlock <= e.at) return make_error("unlock_in_past", "unlock time must be in the future", "unlock_time");
  if (unlock > e.at + kMaxTime) return make_error("unlock_too_far", "lock can be at most MAXTIME", "unlock_time");
  return VeLock{e.amount, unlock};
}

Result<VeLock> increase_amount(const VeLock& cur, const VeEvent& e) {
  if (e.amount == 0) return make_error("zero_amount", "increase must be positive", "amount");
  if (cur.amount == 0) return make_error("no_lock", "no existing lock", "owner");
  if (cur.unlock_time <= e.at) return make_error("lock_expired", "cannot add to an expired lock; withdraw", "owner");
  auto sum = checked_add(cur.amount, e.amount);
  if (!sum) return make_error("amount_overflow", "locked amount would exceed uint256", "amount");
  return VeLock{*sum, cur.unlock_time};
}

Result<VeLock> extend(const VeLock& cur, const VeEvent& e) {
  if (cur.amount == 0) return make_error("no_lock", "no existing lock", "owner");
  if (cur.unlock_time <= e.at) return make_error("lock_expired", "lock expired", "owner");
  const std::uint64_t unlock = round_to_week(e.unlock_time);
  if (unlock <= cur.unlock_time) return make_error("unlock_not_later", "can only extend the lock", "unlock_time");
  if (unlock > e.at + kMaxTime) return make_error("unlock_too_far", "lock can be at most MAXTIME", "unlock_time");
  return VeLock{cur.amount, unlock};
}

Result<VeLock> withdraw(const VeLock& cur, const VeEvent& e) {
  if (cur.amount == 0) return make_error("no_lock", "no existing lock", "owner");
  if (e.at < cur.unlock_time) return make_error("lock_not_expired", "the lock has not expired", "at");
  return VeLock{0, 0};
}
}  // namespace

uint256 power(const VeLock& lock, std::uint64_t t) {
  if (lock.amount == 0 || t >= lock.unlock_time) return 0;
  const uint512_t p = uint512_t(lock.amount) * (lock.unlock_time - t) / kMaxTime;
  return static_cast<uint256>(p);  // ≤ amount, since unlock − t ≤ MAXTIME
}

Result<VeLock> apply(const VeLock& current, const VeEvent& event) {
  // SQLite integers are signed 64-bit, and at + MAXTIME must not wrap.
  constexpr std::uint64_t kLatest = std::uint64_t{1} << 62;
  if (event.at > kLatest) return make_error("invalid_time", "event time out of range", "at");
  if (event.unlock_time > kLatest) return make_error("invalid_time", "unlock time out of range", "unlock_time");
  switch (event.op) {
    case VeEvent::Op::create: return create(current, event);
    case VeEvent::Op::increase_amount: return increase_amount(current, event);
    case VeEvent::Op::extend: return extend(current, event);
    case VeEvent::Op::withdraw: return withdraw(current, event);
  }
  return make_error("invalid_op", "unknown lock operation", "op");
}

std::string_view op_name(VeEvent::Op op) {
  switch (op) {
    case VeEvent::Op::create: return "create";
    case VeEvent::Op::increase_amount: return "increase_amount";
    case VeEvent::Op::extend: return "extend";
    case VeEvent::Op::withdraw: return "withdraw";
  }
  return "unknown";
}

}  // namespace han::registry::vehan
