// Integrity: the ledgers re-derived from their history (veHAN replay, pools = HAN spent, capacity).
#include <map>

#include "codec.h"
#include "han/registry/config.h"
#include "integrity_checks.h"
#include "vehan_rules.h"

namespace han::registry::integrity {

namespace {

std::optional<VeEvent::Op> parse_op(const std::string& s) {
  for (auto op : {VeEvent::Op::create, VeEvent::Op::increase_amount, VeEvent::Op::extend, VeEvent::Op::withdraw}) {
    if (vehan::op_name(op) == s) return op;
  }
  return std::nullopt;
}

struct Derived {
  std::uint64_t credits = 0;
  uint256 spent = 0, burned = 0, sunk = 0;
};

}  // namespace

void check_vehan(sql::Db& db, Findings& f) {
  std::map<Address, VeLock> locks;
  auto& h = db.q("SELECT owner, op, at, amount, unlock_time, amount_after, unlock_after, event_id FROM ve_history "
                 "ORDER BY owner, at, id");
  while (h.step()) {
    const Address owner = h.addr(0);
    const auto op = parse_op(h.text(1));
    const std::string name = "ve_history " + h.text(7);
    if (!op) {
      f.fail(name, "unknown op");
      continue;
    }
    VeEvent e{h.text(7), *op, owner, u256_col(h, 3), h.u64(4), h.u64(2)};
    auto next = vehan::apply(locks[owner], e);
    if (!next) {
      f.fail(name, "replay breaks rule " + next.error().code);
      continue;
    }
    if (next->amount != u256_col(h, 5) || next->unlock_time != h.u64(6)) f.fail(name, "stored state differs from replay");
    locks[owner] = *next;
  }
  auto& cur = db.q("SELECT owner, amount, unlock_time FROM ve_locks");
  std::size_t rows = 0;
  while (cur.step()) {
    ++rows;
    const auto it = locks.find(cur.addr(0));
    if (it == locks.end() || it->second.amount != u256_col(cur, 1) || it->second.unlock_time != cur.u64(2)) {
      f.fail("ve_locks", cur.addr(0).checksummed() + " differs from its history");
    }
  }
  if (rows != locks.size()) f.fail("ve_locks", "owners with history but no lock row");
}

void check_credits(sql::Db& db, Findings& f) {
  std::array<uint256, kPoolCount> pools{};
  std::map<Address, Derived> by_buyer;
  std::map<std::pair<Address, std::uint64_t>, std::uint64_t> credits_by_epoch;
  uint256 total_spent = 0;
  auto& p = db.q("SELECT id, buyer, han_amount, price, credits, epoch, burn_mode FROM credit_purchases ORDER BY id");
  auto& r = db.q("SELECT pool, amount FROM pool_routing WHERE purchase_id = ?1");
  while (p.step()) {
    const std::string name = "purchase " + std::to_string(p.i64(0));
    const uint256 amount = u256_col(p, 2);
    if (u256_col(p, 3) * p.u64(4) != amount) f.fail(name, "credits × price differs from the HAN spent");
    r.reset();
    r.bind(1, p.i64(0));
    uint256 routed = 0, burn = 0, sink = 0;
    int rows = 0;
    while (r.step()) {
      ++rows;
      const uint256 a = u256_col(r, 1);
      routed += a;
      for (std::size_t i = 0; i < kPoolCount; ++i) {
        if (pool_name(static_cast<Pool>(i)) == r.text(0)) pools[i] += a;
      }
      if (r.text(0) == "burn") burn = a;
      if (r.text(0) == "sink") sink = a;
    }
    if (rows != static_cast<int>(kPoolCount) || routed != amount) f.fail(name, "routing does not sum to the HAN spent");
    Derived& d = by_buyer[p.addr(1)];
    d.credits += p.u64(4);
    d.spent += amount;
    const bool direct = p.text(6) == burn_mode_name(BurnMode::direct_burn);
    d.burned += direct ? burn : uint256(0);
    d.sunk += sink + (direct ? uint256(0) : burn);
    credits_by_epoch[{p.addr(1), p.u64(5)}] += p.u64(4);
    total_spent += amount;
  }
  uint256 pool_sum = 0;
  auto& t = db.q("SELECT pool, total FROM pool_totals");
  while (t.step()) {
    for (std::size_t i = 0; i < kPoolCount; ++i) {
      if (pool_name(static_cast<Pool>(i)) == t.text(0) && u256_col(t, 1) != pools[i]) f.fail("pool_totals", t.text(0) + " differs from routing");
    }
    pool_sum += u256_col(t, 1);
  }
  if (pool_sum != total_spent) f.fail("pool_totals", "sum of pools differs from HAN spent");

  auto& c = db.q("SELECT contributor, credits_bought, han_spent, han_burned, han_sunk FROM contributor_totals");
  std::size_t rows = 0;
  while (c.step()) {
    ++rows;
    const Derived& d = by_buyer[c.addr(0)];
    if (d.credits != c.u64(1) || d.spent != u256_col(c, 2) || d.burned != u256_col(c, 3) || d.sunk != u256_col(c, 4)) {
      f.fail("contributor_totals", c.addr(0).checksummed() + " differs from its purchases");
    }
  }
  if (rows != by_buyer.size()) f.fail("contributor_totals", "buyers without totals");

  auto& e = db.q("SELECT contributor, epoch, base, credits, used, "
                 "(SELECT COUNT(*) FROM eligibility l WHERE l.contributor = c.contributor AND l.epoch = c.epoch "
                 "AND l.capacity_used = 1) FROM epoch_capacity c");
  while (e.step()) {
    const std::string name = "capacity " + e.addr(0).checksummed() + " epoch " + std::to_string(e.u64(1));
    if (e.u64(4) > e.u64(2) + e.u64(3)) f.fail(name, "used exceeds base + credits");
    if (e.u64(4) != e.u64(5)) f.fail(name, "used differs from the eligibility records that used capacity");
    if (e.u64(3) != credits_by_epoch[{e.addr(0), e.u64(1)}]) f.fail(name, "credits differ from purchases");
  }
}

}  // namespace han::registry::integrity
