#include "han/registry/config.h"
#include "han/registry/records.h"

namespace han::registry {

std::string_view pool_name(Pool p) {
  static constexpr std::string_view kNames[kPoolCount] = {"burn",    "sink",           "contributor",  "compute",
                                                          "anti_abuse", "infrastructure", "future_staker"};
  return kNames[static_cast<std::size_t>(p)];
}

std::string_view burn_mode_name(BurnMode m) { return m == BurnMode::direct_burn ? "direct_burn" : "sink_transfer"; }

std::string_view role_name(Role r) {
  static constexpr std::string_view kNames[] = {"ingest", "indexer", "auditor", "admin"};
  return kNames[static_cast<std::size_t>(r)];
}

Status validate(const LedgerConfig& c) {
  std::uint64_t sum = 0;
  for (auto bps : c.routing_bps) sum += bps;
  if (sum != 10000) return make_error("invalid_config", "pool routing must sum to 10000 bps", "routing_bps");
  if (c.credit_price_wei == 0) return make_error("invalid_config", "credit price must be positive", "credit_price_wei");
  if (c.epoch_length_s == 0) return make_error("invalid_config", "epoch length must be positive", "epoch_length_s");
  if (c.burn_mode == BurnMode::sink_transfer && c.sink_address.is_zero()) {
    return make_error("invalid_config", "sink_transfer needs a sink address", "sink_address");
  }
  return ok_status();
}

}  // namespace han::registry
