#include "han/chain/indexer.h"

#include <algorithm>

#include "abi_values.h"
#include "han/chain/contracts.h"

namespace han::chain {

using registry::VeEvent;

namespace {

constexpr std::string_view kCursor = "indexer";

struct Decoder {
  abi::Event event;
  VeEvent::Op op = VeEvent::Op::create;
  bool purchase = false;
};

Result<std::vector<Decoder>> decoders() {
  const std::pair<const char*, VeEvent::Op> ve[] = {{"LockCreated", VeEvent::Op::create},
                                                    {"AmountIncreased", VeEvent::Op::increase_amount},
                                                    {"LockExtended", VeEvent::Op::extend},
                                                    {"Withdrawn", VeEvent::Op::withdraw}};
  std::vector<Decoder> out;
  for (const auto& [name, op] : ve) {
    auto e = contract_event("VeHanVault", name);
    if (!e) return e.error();
    out.push_back({*e, op, false});
  }
  auto p = contract_event("MotionCreditManager", "CreditsPurchased");
  if (!p) return p.error();
  out.push_back({*p, VeEvent::Op::create, true});
  return out;
}

std::string event_id(const Log& log) { return log.transaction_hash.hex() + ":" + std::to_string(log.log_index); }

Error bad_event(const Log& log) {
  return make_error("invalid_abi_data", "event " + event_id(log) + " has unexpected fields", "log");
}

// VeHanVault events: (owner, amount, unlockTime, timestamp), (owner, amount, ts), (owner, unlockTime, ts),
// (owner, amount, ts).
Status apply_ve(registry::Registry& reg, const Decoder& d, const Log& log, const std::vector<abi::AbiValue>& v) {
  VeEvent e;
  e.event_id = event_id(log);
  e.op = d.op;
  uint256 unlock = 0;
  bool ok = abiv::get(v.front(), e.owner) && abiv::get(v.back(), e.at);
  if (d.op == VeEvent::Op::create) ok = ok && v.size() == 4 && abiv::get(v[1], e.amount) && abiv::get(v[2], unlock);
  if (d.op == VeEvent::Op::increase_amount || d.op == VeEvent::Op::withdraw)
    ok = ok && v.size() == 3 && abiv::get(v[1], e.amount);
  if (d.op == VeEvent::Op::extend) ok = ok && v.size() == 3 && abiv::get(v[1], unlock);
  if (!ok || unlock > std::numeric_limits<std::uint64_t>::max()) return bad_event(log);
  e.unlock_time = static_cast<std::uint64_t>(unlock);
  if (d.op == VeEvent::Op::withdraw) e.amount = 0;  // the ledger withdraws the whole principal
  return reg.apply_ve_event(e);
}

// CreditsPurchased(buyer, hanAmount, credits, routed[7], timestamp).
Status apply_purchase(registry::Registry& reg, const Log& log, const std::vector<abi::AbiValue>& v) {
  registry::CreditPurchase p;
  p.event_id = event_id(log);
  if (v.size() != 5 || !abiv::get(v[0], p.buyer) || !abiv::get(v[1], p.han_amount) || !abiv::get(v[4], p.at))
    return bad_event(log);
  auto r = reg.purchase_credits(p);
  if (!r) return r.error();
  return ok_status();
}

}  // namespace

Result<IndexerReport> index_chain_events(RpcClient& rpc, registry::Registry& reg, const IndexerConfig& cfg) {
  auto cursor = reg.chain_cursor(kCursor);
  auto head = rpc.block_number();
  auto decs = decoders();
  if (!cursor) return cursor.error();
  if (!head) return head.error();
  if (!decs) return decs.error();
  IndexerReport report;
  report.from_block = std::max(*cursor, cfg.start_block);
  const std::uint64_t depth = std::max<std::uint64_t>(cfg.confirmations, 1) - 1;
  if (*head < depth || *head - depth < report.from_block) {
    report.to_block = report.from_block - (report.from_block > 0 ? 1 : 0);
    return report;
  }
  report.to_block = *head - depth;
  LogFilter filter;
  if (cfg.ve_vault) filter.addresses.push_back(*cfg.ve_vault);
  if (cfg.credit_manager) filter.addresses.push_back(*cfg.credit_manager);
  if (filter.addresses.empty()) return report;
  filter.from_block = report.from_block;
  filter.to_block = report.to_block;
  auto logs = rpc.get_logs(filter);
  if (!logs) return logs.error();
  for (const auto& log : *logs) {
    if (log.removed || log.topics.empty()) continue;
    const auto d = std::find_if(decs->begin(), decs->end(), [&](const Decoder& x) {
      return x.event.topic0() == log.topics.front() &&
             log.address == (x.purchase ? cfg.credit_manager.value_or(Address{}) : cfg.ve_vault.value_or(Address{}));
    });
    if (d == decs->end()) continue;  // other events of these contracts
    auto values = d->event.decode(log.topics, log.data);
    if (!values) return values.error();
    auto applied = d->purchase ? apply_purchase(reg, log, *values) : apply_ve(reg, *d, log, *values);
    if (!applied) return applied.error();
    ++(d->purchase ? report.purchases : report.ve_events);
  }
  if (auto s = reg.set_chain_cursor(kCursor, report.to_block + 1); !s) return s.error();
  return report;
}

}  // namespace han::chain
