// Opening the registry: connections, migrations and the recorded signing domain.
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

struct DomainText {
  std::string name, version, chain_id, contract;
};

DomainText domain_text(const eip712::Domain& d) {
  return {d.name, d.version, to_decimal(d.chain_id), d.verifying_contract.checksummed()};
}

// Records the domain on first open; later opens must name the same one.
Status pin_domain(sql::Db& db, const eip712::Domain& domain) {
  const DomainText t = domain_text(domain);
  const std::pair<const char*, const std::string*> fields[] = {
      {"domain.name", &t.name}, {"domain.version", &t.version}, {"domain.chainId", &t.chain_id},
      {"domain.verifyingContract", &t.contract}};
  sql::Transaction txn(db, true);
  for (const auto& [key, value] : fields) {
    auto stored = meta_get(db, key);
    if (!stored) {
      db.q("INSERT INTO meta(key, value) VALUES(?1, ?2)", key, *value).run();
    } else if (*stored != *value) {
      return make_error("domain_mismatch", "database was created for a different " + std::string(key), key);
    }
  }
  txn.commit();
  return ok_status();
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

Result<std::unique_ptr<Registry>> Registry::open(const std::string& path, const RegistryConfig& config,
                                                 const OpenOptions& options) {
  if (auto v = validate(config.ledger); !v) return v.error();
  auto db = sql::Db::open(path, db_options(options, false));
  if (!db) return db.error();
  if (auto m = migrate(**db); !m) return m.error();
  try {
    if (auto p = pin_domain(**db, config.domain); !p) return p.error();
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
  auto db = sql::Db::open(path, db_options(options, true));
  if (!db) return db.error();
  if (auto v = check_schema_version(**db); !v) return v.error();
  Result<eip712::Domain> domain = make_error("db_error", "unreachable");
  try {
    domain = load_domain(**db);
  } catch (const sql::DbFailure& f) {
    return f.error;
  }
  if (!domain) return domain.error();
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->config.domain = *domain;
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
  return sql::Db::open(path, db_options(options, true));
}

void Registry::Impl::release_reader(std::unique_ptr<sql::Db> db) const {
  std::lock_guard lock(pool_mu);
  if (idle_readers.size() < options.max_idle_readers) idle_readers.push_back(std::move(db));
}

}  // namespace han::registry
