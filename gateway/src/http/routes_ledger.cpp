// Devices, veHAN, Motion Credits, eligibility and (disabled) claims: thin readers of the request that
// hand a checked value to the registry, which owns every rule.
#include "body.h"
#include "han/eip712/oracle_types.h"
#include "han/gateway/log_json.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

using nlohmann::json;
using registry::Role;
using registry::VeEvent;

Answer bind_device(registry::Registry& reg, const Request& req) {
  auto body = json_object_body(req, {"typedData", "signature"});
  if (auto* a = refusal(body)) return *a;
  const json& b = std::get<json>(body);
  if (!b.contains("typedData") || !b["typedData"].is_object()) {
    return error_answer(400, "missing_field", "typedData (a DeviceBinding document) is required", "typedData");
  }
  auto sig_hex = string_field(b, "signature");
  if (auto* a = refusal(sig_hex)) return *a;
  auto binding = eip712::device_binding_from_typed_data(b["typedData"], reg.config().domain);
  if (!binding) {
    Error e = binding.error();
    e.field = "typedData." + e.field;
    return error_answer(400, e);
  }
  auto sig = Signature::from_hex(std::get<std::string>(sig_hex));
  if (!sig) return error_answer(400, "invalid_signature", sig.error().detail, "signature");
  auto before = reg.device_contributor(binding->device);
  if (!before) return library_error(before.error());
  if (auto s = reg.bind_device(*binding, *sig); !s) {
    return library_error(s.error(), {{"device", "typedData.message.device"}, {"contributor", "typedData.message.contributor"}});
  }
  return Answer{*before ? 200 : 201,
                {{"device", binding->device.checksummed()}, {"contributor", binding->contributor.checksummed()},
                 {"boundAt", binding->bound_at}},
                {}};
}

json lock_json(const registry::Registry& reg, const Address& owner, std::uint64_t t) {
  auto lock = reg.ve_lock(owner);
  auto power = reg.ve_power(owner, t);
  return {{"owner", owner.checksummed()}, {"amount", lock ? to_decimal(lock->amount) : "0"},
          {"unlockTime", lock ? lock->unlock_time : 0}, {"power", power ? to_decimal(*power) : "0"}, {"at", t}};
}

// The body's fields for each operation: exactly those it reads.
const std::set<std::string>& ve_fields(VeEvent::Op op) {
  static const std::set<std::string> kCreate{"eventId", "owner", "at", "amount", "unlockTime"},
      kIncrease{"eventId", "owner", "at", "amount"}, kExtend{"eventId", "owner", "at", "unlockTime"},
      kWithdraw{"eventId", "owner", "at"};
  switch (op) {
    case VeEvent::Op::create: return kCreate;
    case VeEvent::Op::increase_amount: return kIncrease;
    case VeEvent::Op::extend: return kExtend;
    case VeEvent::Op::withdraw: break;
  }
  return kWithdraw;
}

// One mirrored VotingEscrow event; which fields it needs depends on the operation.
Answer ve_event(registry::Registry& reg, VeEvent::Op op, const Request& req) {
  auto body = json_object_body(req, ve_fields(op));
  if (auto* a = refusal(body)) return *a;
  const json& b = std::get<json>(body);
  VeEvent e;
  e.op = op;
  auto id = text_field(b, "eventId");
  if (auto* a = refusal(id)) return *a;
  e.event_id = std::get<std::string>(id);
  auto owner = address_field(b, "owner");
  if (auto* a = refusal(owner)) return *a;
  e.owner = std::get<Address>(owner);
  auto at = u64_field(b, "at");
  if (auto* a = refusal(at)) return *a;
  e.at = std::get<std::uint64_t>(at);
  if (op == VeEvent::Op::create || op == VeEvent::Op::increase_amount) {
    auto amount = amount_field(b, "amount");
    if (auto* a = refusal(amount)) return *a;
    e.amount = std::get<uint256>(amount);
  }
  if (op == VeEvent::Op::create || op == VeEvent::Op::extend) {
    auto unlock = u64_field(b, "unlockTime");
    if (auto* a = refusal(unlock)) return *a;
    e.unlock_time = std::get<std::uint64_t>(unlock);
  }
  if (auto s = reg.apply_ve_event(e); !s) return library_error(s.error(), {{"unlock_time", "unlockTime"}, {"event_id", "eventId"}});
  return Answer{200, lock_json(reg, e.owner, e.at), {}};
}

Answer ve_read(const registry::Registry& reg, const RouteContext& ctx, const Request& req) {
  auto owner = address_param(req, "address");
  if (auto* a = refusal(owner)) return *a;
  auto at = u64_query(req, "at", ctx.now());
  if (auto* a = refusal(at)) return *a;
  return Answer{200, lock_json(reg, std::get<Address>(owner), std::get<std::uint64_t>(at)), {}};
}

Answer purchase(registry::Registry& reg, const Request& req) {
  auto body = json_object_body(req, {"eventId", "buyer", "hanAmount", "at"});
  if (auto* a = refusal(body)) return *a;
  const json& b = std::get<json>(body);
  registry::CreditPurchase p;
  auto id = text_field(b, "eventId");
  if (auto* a = refusal(id)) return *a;
  p.event_id = std::get<std::string>(id);
  auto buyer = address_field(b, "buyer");
  if (auto* a = refusal(buyer)) return *a;
  p.buyer = std::get<Address>(buyer);
  auto amount = amount_field(b, "hanAmount");
  if (auto* a = refusal(amount)) return *a;
  p.han_amount = std::get<uint256>(amount);
  auto at = u64_field(b, "at");
  if (auto* a = refusal(at)) return *a;
  p.at = std::get<std::uint64_t>(at);
  auto r = reg.purchase_credits(p);
  if (!r) return library_error(r.error(), {{"han_amount", "hanAmount"}, {"event_id", "eventId"}});
  json routed = json::object();
  for (std::size_t i = 0; i < registry::kPoolCount; ++i) {
    routed[std::string(registry::pool_name(static_cast<registry::Pool>(i)))] = to_decimal(r->routed[i]);
  }
  return Answer{r->replay ? 200 : 201,
                {{"credits", r->credits}, {"epoch", r->epoch}, {"routed", routed}, {"replay", r->replay}}, {}};
}

Answer credits_read(const registry::Registry& reg, const RouteContext& ctx, const Request& req) {
  auto who = address_param(req, "address");
  if (auto* a = refusal(who)) return *a;
  const Address& addr = std::get<Address>(who);
  auto cap = reg.capacity(addr, ctx.now());
  if (!cap) return library_error(cap.error());
  auto totals = reg.contributor_totals(addr);
  if (!totals) return library_error(totals.error());
  const std::uint64_t total = cap->base + cap->credits;
  return Answer{200,
                {{"address", addr.checksummed()}, {"epoch", cap->epoch}, {"baseCapacity", cap->base},
                 {"credits", cap->credits}, {"used", cap->used}, {"available", total > cap->used ? total - cap->used : 0},
                 {"creditsBought", totals->credits_bought}, {"hanSpent", to_decimal(totals->han_spent)},
                 {"hanBurned", to_decimal(totals->han_burned)}, {"hanSunk", to_decimal(totals->han_sunk)}},
                {}};
}

json record_json(const registry::EligibilityRecord& r) {
  return {{"episodeHash", r.episode_hash.hex()}, {"epoch", r.epoch}, {"quality", r.quality}, {"band", r.band},
          {"physics", physics_json(r.physics)}, {"novelty", r.novelty ? json(*r.novelty) : json()},
          {"nearDuplicate", r.near_duplicate}, {"vePower", to_decimal(r.ve_power)},
          {"lockRemainingS", r.lock_remaining_s}, {"daysSinceTge", r.days_since_tge},
          {"creditsBought", r.credits_bought}, {"hanBurnedOrSunk", to_decimal(r.han_burned_or_sunk)},
          {"overCapacity", r.over_capacity}, {"weight", r.weight}, {"recordedAt", r.recorded_at}};
}

Answer eligibility_read(const registry::Registry& reg, const Request& req) {
  auto who = address_param(req, "address");
  if (auto* a = refusal(who)) return *a;
  auto records = reg.eligibility(std::get<Address>(who));
  if (!records) return library_error(records.error());
  json list = json::array();
  double total = 0;
  for (const auto& r : *records) {
    list.push_back(record_json(r));
    total += r.weight;
  }
  // Future reward weight only: nothing here is claimable (SPEC §6.3).
  return Answer{200,
                {{"contributor", std::get<Address>(who).checksummed()}, {"claimable", false},
                 {"totalWeight", total}, {"records", std::move(list)}},
                {}};
}

}  // namespace

void add_ledger_routes(Router& router, const RouteContext& ctx) {
  registry::Registry& reg = *ctx.deps.registry;
  const std::vector<Role> readers{Role::ingest, Role::indexer, Role::auditor};
  router.add({"POST", "/v1/devices", {Role::ingest}, false, false, [&reg](const Request& r) { return bind_device(reg, r); }});
  const std::pair<const char*, VeEvent::Op> ve_ops[] = {{"/v1/vehan/locks", VeEvent::Op::create},
                                                        {"/v1/vehan/locks/increase", VeEvent::Op::increase_amount},
                                                        {"/v1/vehan/locks/extend", VeEvent::Op::extend},
                                                        {"/v1/vehan/locks/withdraw", VeEvent::Op::withdraw}};
  for (const auto& [path, op] : ve_ops) {
    router.add({"POST", path, {Role::indexer}, false, false, [&reg, op = op](const Request& r) { return ve_event(reg, op, r); }});
  }
  router.add({"GET", "/v1/vehan/{address}", readers, false, false, [&reg, &ctx](const Request& r) { return ve_read(reg, ctx, r); }});
  router.add({"POST", "/v1/credits/purchases", {Role::indexer}, false, false, [&reg](const Request& r) { return purchase(reg, r); }});
  router.add({"GET", "/v1/credits/{address}", readers, false, false, [&reg, &ctx](const Request& r) { return credits_read(reg, ctx, r); }});
  router.add({"GET", "/v1/eligibility/{address}", readers, false, false, [&reg](const Request& r) { return eligibility_read(reg, r); }});
  // No role can claim: the registry refuses every claim (claims.h), whoever asks.
  router.add({"POST", "/v1/claims", {}, false, false, [&reg](const Request&) {
    const Status s = reg.claim(Address{});
    return s ? error_answer(403, "claims_disabled", "reward claims are disabled") : library_error(s.error());
  }});
}

}  // namespace han::gateway::http
