#include "config_fields.h"

#include <cmath>
#include <limits>
#include <type_traits>

namespace han::gateway::config_detail {

namespace {

Error invalid(const std::string& name, const std::string& why) {
  return make_error("config_invalid", name + ": " + why, name);
}

Result<std::uint64_t> get_uint(const toml::node& n, const std::string& name, std::uint64_t max) {
  const auto* v = n.as_integer();
  if (!v) return invalid(name, "must be an integer");
  if (v->get() < 0 || static_cast<std::uint64_t>(v->get()) > max) {
    return invalid(name, "must be in [0, " + std::to_string(max) + "]");
  }
  return static_cast<std::uint64_t>(v->get());
}

Result<double> get_real(const toml::node& n, const std::string& name) {
  std::optional<double> v;
  if (const auto* f = n.as_floating_point()) v = f->get();
  if (const auto* i = n.as_integer()) v = static_cast<double>(i->get());
  if (!v) return invalid(name, "must be a number");
  if (!std::isfinite(*v)) return invalid(name, "must be finite");
  return *v;
}

Result<std::string> get_text(const toml::node& n, const std::string& name) {
  const auto* v = n.as_string();
  if (!v) return invalid(name, "must be a string");
  return v->get();
}

Result<bool> get_bool(const toml::node& n, const std::string& name) {
  const auto* v = n.as_boolean();
  if (!v) return invalid(name, "must be true or false");
  return v->get();
}

Result<std::map<std::string, double>> get_weights(const toml::node& n, const std::string& name) {
  const auto* t = n.as_table();
  if (!t) return invalid(name, "must be a table of name = number");
  std::map<std::string, double> out;
  for (const auto& [k, v] : *t) {
    auto x = get_real(v, name + "." + std::string(k.str()));
    if (!x) return x.error();
    out[std::string(k.str())] = *x;
  }
  return out;
}

// A uint256 as an integer or a decimal string (TOML integers stop at 2^63 − 1).
Result<uint256> get_u256(const toml::node& n, const std::string& name) {
  if (const auto* i = n.as_integer()) {
    if (i->get() < 0) return invalid(name, "must not be negative");
    return uint256(static_cast<std::uint64_t>(i->get()));
  }
  auto s = get_text(n, name);
  if (!s) return invalid(name, "must be an integer or a decimal string");
  auto v = parse_uint256_decimal(*s);
  if (!v) return invalid(name, "is not a decimal uint256");
  return *v;
}

Result<Address> get_address(const toml::node& n, const std::string& name) {
  auto s = get_text(n, name);
  if (!s) return s.error();
  auto a = Address::parse(*s);
  if (!a) return invalid(name, a.error().detail);
  return *a;
}

template <typename T>
Status assign(Result<T> r, T& out) {
  if (!r) return r.error();
  out = std::move(*r);
  return ok_status();
}

// A plain field whose C++ type picks the reader.
template <typename Get>
Field plain(std::string section, std::string key, Get get) {
  using T = std::remove_reference_t<decltype(get(std::declval<GatewayConfig&>()))>;
  Field f{std::move(section), std::move(key), std::is_same_v<T, std::string>, {}};
  f.set = [get](const toml::node& n, GatewayConfig& c, const std::string& name) -> Status {
    T& out = get(c);
    if constexpr (std::is_same_v<T, bool>) {
      return assign(get_bool(n, name), out);
    } else if constexpr (std::is_integral_v<T>) {
      auto v = get_uint(n, name, std::numeric_limits<T>::max());
      if (!v) return v.error();
      out = static_cast<T>(*v);
      return ok_status();
    } else if constexpr (std::is_floating_point_v<T>) {
      return assign(get_real(n, name), out);
    } else if constexpr (std::is_same_v<T, std::string>) {
      return assign(get_text(n, name), out);
    } else {
      return assign(get_weights(n, name), out);
    }
  };
  return f;
}

Status set_routing(const toml::node& n, GatewayConfig& c, const std::string& name) {
  const auto* t = n.as_table();
  if (!t) return invalid(name, "must be a table of pool = bps");
  std::array<std::uint32_t, registry::kPoolCount> bps{};
  for (const auto& [k, v] : *t) {
    std::size_t i = 0;
    while (i < registry::kPoolCount && registry::pool_name(static_cast<registry::Pool>(i)) != k.str()) ++i;
    const std::string key = name + "." + std::string(k.str());
    if (i == registry::kPoolCount) return invalid(key, "unknown pool");
    auto b = get_uint(v, key, 10000);
    if (!b) return b.error();
    bps[i] = static_cast<std::uint32_t>(*b);
  }
  c.registry.ledger.routing_bps = bps;
  return ok_status();
}

Status set_burn_mode(const toml::node& n, GatewayConfig& c, const std::string& name) {
  auto s = get_text(n, name);
  if (!s) return s.error();
  if (*s == "direct_burn") {
    c.registry.ledger.burn_mode = registry::BurnMode::direct_burn;
  } else if (*s == "sink_transfer") {
    c.registry.ledger.burn_mode = registry::BurnMode::sink_transfer;
  } else {
    return invalid(name, "must be \"direct_burn\" or \"sink_transfer\"");
  }
  return ok_status();
}

Status set_oracles(const toml::node& n, GatewayConfig& c, const std::string& name) {
  const auto* a = n.as_array();
  if (!a) return invalid(name, "must be an array of addresses");
  std::vector<Address> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto addr = get_address(*a->get(i), name + "[" + std::to_string(i) + "]");
    if (!addr) return addr.error();
    out.push_back(*addr);
  }
  c.quorum.oracles = std::move(out);
  return ok_status();
}

// [{ url = "http://HOST:PORT", key_file = "PATH" }, …]
Status set_cosigners(const toml::node& n, GatewayConfig& c, const std::string& name) {
  const auto* a = n.as_array();
  if (!a) return invalid(name, "must be an array of { url, key_file } tables");
  std::vector<CosignerEndpoint> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string at = name + "[" + std::to_string(i) + "]";
    const auto* t = a->get(i)->as_table();
    if (!t) return invalid(at, "must be a table { url, key_file }");
    CosignerEndpoint e;
    for (const auto& [k, v] : *t) {
      auto text = get_text(v, at + "." + std::string(k.str()));
      if (!text) return text.error();
      if (k.str() == "url") {
        e.url = *text;
      } else if (k.str() == "key_file") {
        e.key_file = *text;
      } else {
        return invalid(at + "." + std::string(k.str()), "unknown key (url, key_file)");
      }
    }
    if (!e.url.starts_with("http://")) return invalid(at + ".url", "must be http://HOST:PORT");
    if (e.key_file.empty()) return invalid(at + ".key_file", "is required");
    out.push_back(std::move(e));
  }
  c.quorum.cosigners = std::move(out);
  return ok_status();
}

// "" or an address; "" (or the zero address) means the domain's verifyingContract.
Status set_proof_registry(const toml::node& n, GatewayConfig& c, const std::string& name) {
  auto s = get_text(n, name);
  if (!s) return s.error();
  if (s->empty()) {
    c.chain.proof_registry = Address{};
    return ok_status();
  }
  return assign(get_address(n, name), c.chain.proof_registry);
}

std::vector<Field> make_fields() {
  using C = GatewayConfig;
  std::vector<Field> f = {
      plain("", "development", [](C& c) -> bool& { return c.development; }),
      {"domain", "chain_id", false,
       [](const toml::node& n, C& c, const std::string& name) { return assign(get_u256(n, name), c.registry.domain.chain_id); }},
      {"domain", "verifying_contract", true,
       [](const toml::node& n, C& c, const std::string& name) {
         return assign(get_address(n, name), c.registry.domain.verifying_contract);
       }},
      plain("ledger", "tge_time", [](C& c) -> auto& { return c.registry.ledger.tge_time; }),
      plain("ledger", "epoch_length_s", [](C& c) -> auto& { return c.registry.ledger.epoch_length_s; }),
      plain("ledger", "base_capacity", [](C& c) -> auto& { return c.registry.ledger.base_capacity; }),
      {"ledger", "credit_price_wei", false,
       [](const toml::node& n, C& c, const std::string& name) {
         return assign(get_u256(n, name), c.registry.ledger.credit_price_wei);
       }},
      {"ledger", "routing_bps", false, set_routing},
      {"ledger", "burn_mode", true, set_burn_mode},
      {"ledger", "sink_address", true,
       [](const toml::node& n, C& c, const std::string& name) {
         return assign(get_address(n, name), c.registry.ledger.sink_address);
       }},
      plain("quality", "score_weights", [](C& c) -> auto& { return c.quality.score_weights; }),
      plain("quality", "lambda0", [](C& c) -> auto& { return c.quality.lambda0; }),
      plain("quality", "lambda1", [](C& c) -> auto& { return c.quality.lambda1; }),
      plain("quality", "lambda2", [](C& c) -> auto& { return c.quality.lambda2; }),
      plain("quality", "novelty_alpha", [](C& c) -> auto& { return c.quality.novelty_alpha; }),
      plain("quality", "task_weights", [](C& c) -> auto& { return c.quality.task_weights; }),
      plain("quality", "default_task_weight", [](C& c) -> auto& { return c.quality.default_task_weight; }),
      plain("quality", "diversity_gain", [](C& c) -> auto& { return c.quality.diversity_gain; }),
      plain("quality", "near_duplicate_below", [](C& c) -> auto& { return c.quality.near_duplicate_below; }),
      plain("quality", "ann_m", [](C& c) -> auto& { return c.quality.ann_m; }),
      plain("quality", "ann_ef_construction", [](C& c) -> auto& { return c.quality.ann_ef_construction; }),
      plain("quality", "ann_ef_search", [](C& c) -> auto& { return c.quality.ann_ef_search; }),
      plain("episodes", "max_duration_s", [](C& c) -> auto& { return c.episodes.max_duration_s; }),
      plain("episodes", "max_embedding_dim", [](C& c) -> auto& { return c.episodes.max_embedding_dim; }),
      plain("episodes", "max_capture_age_s", [](C& c) -> auto& { return c.episodes.max_capture_age_s; }),
      plain("episodes", "max_future_skew_s", [](C& c) -> auto& { return c.episodes.max_future_skew_s; }),
      plain("gate", "robot", [](C& c) -> auto& { return c.robot; }),
      plain("gate", "config", [](C& c) -> auto& { return c.gate_config_path; }),
      plain("gate", "robots_dir", [](C& c) -> auto& { return c.robots_dir; }),
      plain("server", "listen", [](C& c) -> auto& { return c.server.listen; }),
      plain("server", "io_threads", [](C& c) -> auto& { return c.server.io_threads; }),
      plain("server", "validator_workers", [](C& c) -> auto& { return c.server.validator_workers; }),
      plain("server", "max_body_bytes", [](C& c) -> auto& { return c.server.max_body_bytes; }),
      plain("server", "max_header_bytes", [](C& c) -> auto& { return c.server.max_header_bytes; }),
      plain("server", "read_timeout_ms", [](C& c) -> auto& { return c.server.read_timeout_ms; }),
      plain("server", "header_timeout_ms", [](C& c) -> auto& { return c.server.header_timeout_ms; }),
      plain("server", "max_connections", [](C& c) -> auto& { return c.server.max_connections; }),
      plain("server", "max_connections_per_ip", [](C& c) -> auto& { return c.server.max_connections_per_ip; }),
      plain("server", "queue_capacity", [](C& c) -> auto& { return c.server.queue_capacity; }),
      plain("server", "queue_per_key", [](C& c) -> auto& { return c.server.queue_per_key; }),
      plain("server", "rate_per_s", [](C& c) -> auto& { return c.server.rate_per_s; }),
      plain("server", "rate_burst", [](C& c) -> auto& { return c.server.rate_burst; }),
      plain("server", "checkpoint_interval_s", [](C& c) -> auto& { return c.server.checkpoint_interval_s; }),
      plain("quorum", "m", [](C& c) -> auto& { return c.quorum.m; }),
      {"quorum", "oracles", false, set_oracles},
      {"quorum", "cosigners", false, set_cosigners},
      plain("quorum", "timeout_ms", [](C& c) -> auto& { return c.quorum.timeout_ms; }),
      plain("quorum", "max_skew_s", [](C& c) -> auto& { return c.quorum.max_skew_s; }),
      plain("quorum", "page_entries", [](C& c) -> auto& { return c.quorum.page_entries; }),
      plain("chain", "enabled", [](C& c) -> auto& { return c.chain.enabled; }),
      plain("chain", "rpc_url", [](C& c) -> auto& { return c.chain.rpc_url; }),
      {"chain", "proof_registry", true, set_proof_registry},
      plain("chain", "keystore", [](C& c) -> auto& { return c.chain.keystore; }),
      plain("chain", "password_file", [](C& c) -> auto& { return c.chain.password_file; }),
      plain("chain", "anchor_interval_s", [](C& c) -> auto& { return c.chain.anchor_interval_s; }),
      plain("chain", "confirmations", [](C& c) -> auto& { return c.chain.confirmations; }),
      plain("chain", "resend_after_s", [](C& c) -> auto& { return c.chain.resend_after_s; }),
      plain("chain", "rpc_timeout_ms", [](C& c) -> auto& { return c.chain.rpc_timeout_ms; }),
  };
  return f;
}

}  // namespace

const std::vector<Field>& fields() {
  static const std::vector<Field> kFields = make_fields();
  return kFields;
}

const std::vector<std::string>& sections() {
  static const std::vector<std::string> kSections = {"domain", "ledger", "quality", "episodes", "gate", "server", "quorum", "chain"};
  return kSections;
}

}  // namespace han::gateway::config_detail
