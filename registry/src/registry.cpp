// Opening the registry: connections, migrations and the recorded signing domain.
#include <cstdlib>
#include <limits>
#include <thread>

#include "migrations.h"
#include "registry_impl.h"

namespace han::registry {

namespace {

constexpr const char* kMetaGet = "SELECT value FROM meta WHERE key = ?1";

std::optional<std::string> meta_get(sql::Db& db, const char* key) {
  auto& st = db.q(kMetaGet, key);
  if (!st.step()) return std::nullopt;
  return st.text(0);
}

using PinnedValues = std::vector<std::pair<std::string, std::string>>;

PinnedValues domain_values(const eip712::Domain& d) {
  return {{"domain.name", d.name}, {"domain.version", d.version}, {"domain.chainId", to_decimal(d.chain_id)},
          {"domain.verifyingContract", d.verifying_contract.checksummed()}};
}

std::string join_bps(const std::array<std::uint32_t, kPoolCount>& bps) {
  std::string out;
  for (auto b : bps) out += (out.empty() ? "" : ",") + std::to_string(b);
  return out;
}

// The rules every ledger entry was computed under: a different price, TGE or routing later would make
// the recorded history disagree with itself.
PinnedValues ledger_values(const LedgerConfig& c) {
  return {{"ledger.tge_time", std::to_string(c.tge_time)},
          {"ledger.epoch_length_s", std::to_string(c.epoch_length_s)},
          {"ledger.base_capacity", std::to_string(c.base_capacity)},
          {"ledger.credit_price_wei", to_decimal(c.credit_price_wei)},
          {"ledger.routing_bps", join_bps(c.routing_bps)},
          {"ledger.burn_mode", std::string(burn_mode_name(c.burn_mode))},
          {"ledger.sink_address", c.sink_address.checksummed()}};
}

// Records the values on first open; later opens must name the same ones (`code`, field = the key).
void pin_values(sql::Db& db, const PinnedValues& values, const char* code, std::optional<Error>& refused) {
  for (const auto& [key, value] : values) {
    auto stored = meta_get(db, key.c_str());
    if (!stored) {
      db.q("INSERT INTO meta(key, value) VALUES(?1, ?2)", key, value).run();
    } else if (*stored != value) {
      refused = make_error(code, "database was created with a different " + key + " (" + *stored + ")", key);
      return;
    }
  }
}

Status pin_config(sql::Db& db, const RegistryConfig& config) {
  sql::Transaction txn(db, true);
  std::optional<Error> refused;
  pin_values(db, domain_values(config.domain), "domain_mismatch", refused);
  if (!refused) pin_values(db, ledger_values(config.ledger), "ledger_config_mismatch", refused);
  if (refused) return *refused;
  txn.commit();
  return ok_status();
}

// The ledger config a database recorded (absent keys keep the defaults: databases from before pinning).
Result<LedgerConfig> load_ledger(sql::Db& db) {
  LedgerConfig c;
  auto number = [&](const char* key, std::uint64_t& out) -> bool {
    auto v = meta_get(db, key);
    if (!v) return true;
    auto n = parse_uint256_decimal(*v);
    if (!n || *n > std::numeric_limits<std::uint64_t>::max()) return false;
    out = static_cast<std::uint64_t>(*n);
    return true;
  };
  bool ok = number("ledger.tge_time", c.tge_time) && number("ledger.epoch_length_s", c.epoch_length_s) &&
            number("ledger.base_capacity", c.base_capacity);
  if (auto price = meta_get(db, "ledger.credit_price_wei")) {
    auto p = parse_uint256_decimal(*price);
    ok = ok && p.ok();
    if (p) c.credit_price_wei = *p;
  }
  if (auto bps = meta_get(db, "ledger.routing_bps")) {
    std::size_t i = 0, pos = 0;
    for (; i < kPoolCount && pos <= bps->size(); ++i) {
      const std::size_t comma = std::min(bps->find(',', pos), bps->size());
      c.routing_bps[i] = static_cast<std::uint32_t>(std::strtoul(bps->substr(pos, comma - pos).c_str(), nullptr, 10));
      pos = comma + 1;
    }
    ok = ok && i == kPoolCount;
  }
  if (auto mode = meta_get(db, "ledger.burn_mode")) c.burn_mode = *mode == "sink_transfer" ? BurnMode::sink_transfer : BurnMode::direct_burn;
  if (auto sink = meta_get(db, "ledger.sink_address")) {
    auto a = Address::parse(*sink);
    ok = ok && a.ok();
    if (a) c.sink_address = *a;
  }
  if (!ok) return make_error("db_corrupt", "recorded ledger config does not parse");
  return c;
}

Result<eip712::Domain> load_domain(sql::Db& db) {
  sql::Transaction txn(db, false);
  auto name = meta_get(db, "domain.name");
  auto version = meta_get(db, "domain.version");
  auto chain = meta_get(db, "domain.chainId");
  auto contract = meta_get(db, "domain.verifyingContract");
  txn.commit();
  if (!name || !version || !chain || !contract) return make_error("not_a_registry", "database has no recorded domain");
  auto chain_id = parse_uint256_decimal(*chain);
  auto address = Address::parse(*contract);
  if (!chain_id || !address) return make_error("db_corrupt", "recorded domain does not parse");
  return eip712::Domain{*name, *version, *chain_id, *address};
}

sql::Db::Options db_options(const OpenOptions& o, bool read_only) {
  return {read_only, o.durable, o.busy_timeout_ms};
}

}  // namespace

Registry::Registry(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Registry::~Registry() = default;

const RegistryConfig& Registry::config() const { return impl_->config; }

Status Registry::pin_oracle_signers(const std::vector<Address>& signers) {
  std::string joined;
  for (const auto& a : signers) joined += (joined.empty() ? "" : ",") + a.checksummed();
  return impl_->write([&](sql::Db& db) -> Status {
    std::optional<Error> refused;
    pin_values(db, {{"oracle.signers", joined}}, "oracle_key_mismatch", refused);
    if (refused) return *refused;
    return ok_status();
  });
}

Result<std::unique_ptr<Registry>> Registry::open(const std::string& path, const RegistryConfig& config,
                                                 const OpenOptions& options) {
  if (auto v = validate(config.ledger); !v) return v.error();
  auto db = sql::open_db(path, db_options(options, false));
  if (!db) return db.error();
  if (auto m = migrate(**db); !m) return m.error();
  try {
    if (auto p = pin_config(**db, config); !p) return p.error();
  } catch (const sql::DbFailure& f) {
    return f.error;
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->config = config;
  impl->options = options;
  impl->writer = std::move(*db);
  return std::unique_ptr<Registry>(new Registry(std::move(impl)));
}

Result<std::unique_ptr<Registry>> Registry::open_read_only(const std::string& path, const OpenOptions& options) {
  auto db = sql::open_db(path, db_options(options, true));
  if (!db) return db.error();
  if (auto v = check_schema_version(**db); !v) return v.error();
  Result<eip712::Domain> domain = make_error("db_error", "unreachable");
  Result<LedgerConfig> ledger = make_error("db_error", "unreachable");
  try {
    domain = load_domain(**db);
    if (domain) {
      sql::Transaction txn(**db, false);
      ledger = load_ledger(**db);
      txn.commit();
    }
  } catch (const sql::DbFailure& f) {
    return f.error;
  }
  if (!domain) return domain.error();
  if (!ledger) return ledger.error();
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->config.domain = *domain;
  impl->config.ledger = *ledger;
  impl->options = options;
  impl->idle_readers.push_back(std::move(*db));
  return std::unique_ptr<Registry>(new Registry(std::move(impl)));
}

Result<std::unique_ptr<sql::Db>> Registry::Impl::acquire_reader() const {
  {
    std::lock_guard lock(pool_mu);
    if (!idle_readers.empty()) {
      auto db = std::move(idle_readers.back());
      idle_readers.pop_back();
      return db;
    }
  }
  return sql::open_db(path, db_options(options, true));
}

void Registry::Impl::release_reader(std::unique_ptr<sql::Db> db) const {
  std::lock_guard lock(pool_mu);
  if (idle_readers.size() < options.max_idle_readers) idle_readers.push_back(std::move(db));
}

}  // namespace han::registry
