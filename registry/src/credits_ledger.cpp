#include "credits_ledger.h"

#include <limits>

#include "chain_events.h"
#include "codec.h"
#include "registry_impl.h"

namespace han::registry {

namespace credits {

std::uint64_t epoch_of(const LedgerConfig& cfg, std::uint64_t t) {
  return t < cfg.tge_time ? 0 : (t - cfg.tge_time) / cfg.epoch_length_s;
}

std::array<uint256, kPoolCount> route(const uint256& amount, const std::array<std::uint32_t, kPoolCount>& bps) {
  using boost::multiprecision::uint512_t;
  std::array<uint256, kPoolCount> out{};
  uint256 assigned = 0;
  std::size_t largest = 0;
  for (std::size_t i = 0; i < kPoolCount; ++i) {
    out[i] = static_cast<uint256>(uint512_t(amount) * bps[i] / 10000);
    assigned += out[i];
    if (bps[i] > bps[largest]) largest = i;
  }
  out[largest] += amount - assigned;
  return out;
}

CapacityState capacity(sql::Db& db, const LedgerConfig& cfg, const Address& contributor, std::uint64_t epoch) {
  auto& st = db.q("SELECT base, credits, used FROM epoch_capacity WHERE contributor = ?1 AND epoch = ?2",
                  contributor, epoch);
  if (!st.step()) return {epoch, cfg.base_capacity, 0, 0};
  CapacityState s{epoch, st.u64(0), st.u64(1), st.u64(2)};
  st.reset();
  return s;
}

namespace {
void ensure_row(sql::Db& db, const LedgerConfig& cfg, const Address& contributor, std::uint64_t epoch) {
  db.q("INSERT INTO epoch_capacity(contributor, epoch, base, credits, used) VALUES(?1, ?2, ?3, 0, 0) "
       "ON CONFLICT DO NOTHING",
       contributor, epoch, cfg.base_capacity)
      .run();
}
}  // namespace

bool try_use(sql::Db& db, const LedgerConfig& cfg, const Address& contributor, std::uint64_t epoch) {
  ensure_row(db, cfg, contributor, epoch);
  db.q("UPDATE epoch_capacity SET used = used + 1 WHERE contributor = ?1 AND epoch = ?2 AND used < base + credits",
       contributor, epoch)
      .run();
  return db.changes() == 1;
}

ContributorTotals totals(sql::Db& db, const Address& contributor) {
  auto& st = db.q("SELECT credits_bought, han_spent, han_burned, han_sunk FROM contributor_totals WHERE contributor = ?1",
                  contributor);
  if (!st.step()) return {};
  ContributorTotals t{st.u64(0), u256_col(st, 1), u256_col(st, 2), u256_col(st, 3)};
  st.reset();
  return t;
}

namespace {

Result<uint256> add(const uint256& a, const uint256& b) {
  auto s = checked_add(a, b);
  if (!s) return make_error("amount_overflow", "ledger total would exceed uint256", "han_amount");
  return *s;
}

Status add_pool_totals(sql::Db& db, const std::array<uint256, kPoolCount>& routed) {
  for (std::size_t i = 0; i < kPoolCount; ++i) {
    const auto name = pool_name(static_cast<Pool>(i));
    uint256 cur = 0;
    auto& st = db.q("SELECT total FROM pool_totals WHERE pool = ?1", name);
    if (st.step()) cur = u256_col(st, 0);
    st.reset();
    auto next = add(cur, routed[i]);
    if (!next) return next.error();
    db.q("INSERT INTO pool_totals(pool, total) VALUES(?1, ?2) ON CONFLICT(pool) DO UPDATE SET total = ?2", name,
         to_decimal(*next))
        .run();
  }
  return ok_status();
}

Status add_contributor_totals(sql::Db& db, const LedgerConfig& cfg, const Address& who, std::uint64_t credits,
                              const uint256& spent, const std::array<uint256, kPoolCount>& routed) {
  ContributorTotals t = totals(db, who);
  if (credits > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) - t.credits_bought) {
    return make_error("credits_overflow", "credit total too large", "han_amount");
  }
  const uint256& burn_pool = routed[static_cast<std::size_t>(Pool::burn)];
  const uint256& sink_pool = routed[static_cast<std::size_t>(Pool::sink)];
  const bool direct = cfg.burn_mode == BurnMode::direct_burn;
  auto spent_total = add(t.han_spent, spent);
  auto burned = add(t.han_burned, direct ? burn_pool : uint256(0));
  auto sunk = add(t.han_sunk, sink_pool + (direct ? uint256(0) : burn_pool));
  if (!spent_total || !burned || !sunk) return make_error("amount_overflow", "contributor total too large", "han_amount");
  db.q("INSERT INTO contributor_totals(contributor, credits_bought, han_spent, han_burned, han_sunk) "
       "VALUES(?1, ?2, ?3, ?4, ?5) ON CONFLICT(contributor) DO UPDATE SET credits_bought = ?2, han_spent = ?3, "
       "han_burned = ?4, han_sunk = ?5",
       who, t.credits_bought + credits, to_decimal(*spent_total), to_decimal(*burned), to_decimal(*sunk))
      .run();
  return ok_status();
}

Result<PurchaseReceipt> stored_receipt(sql::Db& db, const std::string& event_id) {
  PurchaseReceipt r;
  r.replay = true;
  auto& st = db.q("SELECT id, credits, epoch FROM credit_purchases WHERE event_id = ?1", event_id);
  if (!st.step()) return make_error("db_corrupt", "replayed purchase has no record", "event_id");
  const std::int64_t id = st.i64(0);
  r.credits = st.u64(1);
  r.epoch = st.u64(2);
  st.reset();
  auto& rt = db.q("SELECT pool, amount FROM pool_routing WHERE purchase_id = ?1", id);
  while (rt.step()) {
    const std::string pool = rt.text(0);
    for (std::size_t i = 0; i < kPoolCount; ++i) {
      if (pool_name(static_cast<Pool>(i)) == pool) r.routed[i] = u256_col(rt, 1);
    }
  }
  return r;
}

}  // namespace

}  // namespace credits

Result<PurchaseReceipt> Registry::purchase_credits(const CreditPurchase& p) {
  const LedgerConfig& cfg = impl_->config.ledger;
  return impl_->write([&](sql::Db& db) -> Result<PurchaseReceipt> {
    const std::string payload = p.buyer.checksummed() + "|" + to_decimal(p.han_amount) + "|" + std::to_string(p.at);
    auto seen = chain_events::claim_id(db, p.event_id, "credits", payload);
    if (!seen) return seen.error();
    if (*seen) return credits::stored_receipt(db, p.event_id);
    if (p.han_amount == 0) return make_error("zero_amount", "purchase amount must be positive", "han_amount");
    if (p.han_amount % cfg.credit_price_wei != 0) {
      return make_error("not_whole_credits", "amount must be a whole number of credits at the price", "han_amount");
    }
    const uint256 credits = p.han_amount / cfg.credit_price_wei;
    if (credits > uint256(std::numeric_limits<std::int64_t>::max())) {
      return make_error("credits_overflow", "too many credits in one purchase", "han_amount");
    }
    PurchaseReceipt r;
    r.credits = static_cast<std::uint64_t>(credits);
    r.epoch = credits::epoch_of(cfg, p.at);
    r.routed = credits::route(p.han_amount, cfg.routing_bps);

    const std::int64_t id = sql::inserted_id(
        db.q("INSERT INTO credit_purchases(event_id, buyer, han_amount, price, credits, epoch, purchased_at, burn_mode) "
             "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) RETURNING id",
             p.event_id, p.buyer, to_decimal(p.han_amount), to_decimal(cfg.credit_price_wei), r.credits, r.epoch, p.at,
             burn_mode_name(cfg.burn_mode)));
    for (std::size_t i = 0; i < kPoolCount; ++i) {
      db.q("INSERT INTO pool_routing(purchase_id, pool, bps, amount) VALUES(?1, ?2, ?3, ?4)", id,
           pool_name(static_cast<Pool>(i)), cfg.routing_bps[i], to_decimal(r.routed[i]))
          .run();
    }
    if (auto s = credits::add_pool_totals(db, r.routed); !s) return s.error();
    if (auto s = credits::add_contributor_totals(db, cfg, p.buyer, r.credits, p.han_amount, r.routed); !s) {
      return s.error();
    }
    db.q("INSERT INTO epoch_capacity(contributor, epoch, base, credits, used) VALUES(?1, ?2, ?3, ?4, 0) "
         "ON CONFLICT(contributor, epoch) DO UPDATE SET credits = epoch_capacity.credits + ?4",
         p.buyer, r.epoch, cfg.base_capacity, r.credits)
        .run();
    return r;
  });
}

Result<CapacityState> Registry::capacity(const Address& contributor, std::uint64_t t) const {
  return impl_->read([&](sql::Db& db) -> Result<CapacityState> {
    return credits::capacity(db, impl_->config.ledger, contributor, credits::epoch_of(impl_->config.ledger, t));
  });
}

Result<ContributorTotals> Registry::contributor_totals(const Address& contributor) const {
  return impl_->read([&](sql::Db& db) -> Result<ContributorTotals> { return credits::totals(db, contributor); });
}

Result<std::array<uint256, kPoolCount>> Registry::pool_totals() const {
  return impl_->read([](sql::Db& db) -> Result<std::array<uint256, kPoolCount>> {
    std::array<uint256, kPoolCount> out{};
    auto& st = db.q("SELECT pool, total FROM pool_totals");
    while (st.step()) {
      const std::string pool = st.text(0);
      for (std::size_t i = 0; i < kPoolCount; ++i) {
        if (pool_name(static_cast<Pool>(i)) == pool) out[i] = u256_col(st, 1);
      }
    }
    return out;
  });
}

std::uint64_t Registry::epoch_of(std::uint64_t t) const { return credits::epoch_of(impl_->config.ledger, t); }

}  // namespace han::registry
