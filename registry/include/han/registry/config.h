// Registry configuration: plain values (the gateway loads them from config/) and open options.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "han/eip712/oracle_types.h"
#include "han/eip712/uint256.h"

namespace han::registry {

/// The pools a Motion Credit purchase routes HAN to (SPEC §6.2), in this order everywhere.
enum class Pool : std::uint8_t { burn, sink, contributor, compute, anti_abuse, infrastructure, future_staker };
inline constexpr std::size_t kPoolCount = 7;
std::string_view pool_name(Pool p);

/// How the `burn` pool leaves circulation: HAN's own burn() or a transfer to an immutable sink address.
enum class BurnMode : std::uint8_t { direct_burn, sink_transfer };
std::string_view burn_mode_name(BurnMode m);

struct LedgerConfig {
  std::uint64_t tge_time = 0;              ///< Unix seconds; epoch 0 starts here
  std::uint64_t epoch_length_s = 604800;   ///< default one week
  std::uint64_t base_capacity = 0;         ///< reward-eligible submissions per contributor per epoch
  uint256 credit_price_wei = 1;            ///< HAN wei per Motion Credit (> 0)
  std::array<std::uint32_t, kPoolCount> routing_bps{10000, 0, 0, 0, 0, 0, 0};  ///< sums to 10000
  BurnMode burn_mode = BurnMode::direct_burn;
  Address sink_address;                    ///< required (non-zero) for sink_transfer
};

/// Fails (`invalid_config`, field names the value) unless the ledger rules can hold.
Status validate(const LedgerConfig& c);

struct RegistryConfig {
  eip712::Domain domain;  ///< signs attestations and checkpoints; fixed for the life of a database
  LedgerConfig ledger;
};

struct OpenOptions {
  int busy_timeout_ms = 5000;  ///< bounded wait for another process's write lock, then `db_busy`
  bool durable = true;         ///< synchronous=FULL; false (OFF: a crash may lose commits) only for benchmarks
  unsigned max_idle_readers = 8;
};

/// veHAN constants (SPEC §6.1, Curve VotingEscrow).
inline constexpr std::uint64_t kWeek = 604800;
inline constexpr std::uint64_t kMaxTime = 4ull * 365 * 86400;

}  // namespace han::registry
