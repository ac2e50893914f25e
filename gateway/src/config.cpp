// config/gateway.toml and the HAN_<SECTION>_<KEY> environment overrides: every key known and checked.
#include <unistd.h>

#include <cctype>
#include <fstream>
#include <memory>
#include <sstream>

#include "config_fields.h"

extern char** environ;

namespace han::gateway {

namespace {

using config_detail::Field;

const Field* find_field(const std::string& section, std::string_view key) {
  for (const auto& f : config_detail::fields()) {
    if (f.section == section && f.key == key) return &f;
  }
  return nullptr;
}

bool is_section(const std::string& s) {
  for (const auto& known : config_detail::sections()) {
    if (known == s) return true;
  }
  return false;
}

Error unknown_key(const std::string& name, std::string_view where) {
  return make_error("config_invalid", "unknown key " + name + " in " + std::string(where), name);
}

Status apply_file(const toml::table& doc, GatewayConfig& c, std::string_view source) {
  for (const auto& [k, v] : doc) {
    const std::string key(k.str());
    if (const auto* t = v.as_table(); t && is_section(key)) {
      for (const auto& [kk, vv] : *t) {
        const Field* f = find_field(key, kk.str());
        if (!f) return unknown_key(key + "." + std::string(kk.str()), source);
        if (auto s = f->set(vv, c, f->name()); !s) return s.error();
      }
      continue;
    }
    const Field* f = find_field("", key);
    if (!f) return unknown_key(key, source);
    if (auto s = f->set(v, c, f->name()); !s) return s.error();
  }
  return ok_status();
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// HAN_<SECTION>_<KEY>=value. A value is read as TOML (numbers, booleans, inline tables), else as a string;
// keys that take a string always use the text as is.
Status apply_env_value(const std::string& var, const std::string& value, GatewayConfig& c) {
  const std::string rest = var.substr(4);
  const std::size_t cut = rest.find('_');
  const std::string section = rest == "DEVELOPMENT" ? "" : lower(rest.substr(0, cut));
  const std::string key = rest == "DEVELOPMENT" ? "development" : lower(rest.substr(cut + 1));
  const Field* f = find_field(section, key);
  if (!f) return unknown_key(section + "." + key, "environment variable " + var);
  toml::table holder;
  if (!f->text) {
    try {
      holder = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      holder = toml::table{};
    }
  }
  if (!holder.contains("v")) holder.insert_or_assign("v", value);
  auto s = f->set(*holder.get("v"), c, f->name());
  if (!s) return make_error(s.error().code, s.error().detail + " (from " + var + ")", s.error().field);
  return ok_status();
}

Status apply_env(const std::map<std::string, std::string>& env, GatewayConfig& c) {
  for (const auto& [var, value] : env) {
    if (var.rfind("HAN_", 0) != 0) continue;
    const std::string rest = var.substr(4);
    const std::size_t cut = rest.find('_');
    const bool top = rest == "DEVELOPMENT";
    if (!top && (cut == std::string::npos || !is_section(lower(rest.substr(0, cut))))) continue;  // not ours
    if (auto s = apply_env_value(var, value, c); !s) return s;
  }
  return ok_status();
}

std::map<std::string, std::string> process_env() {
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string_view kv(*e);
    const std::size_t eq = kv.find('=');
    if (eq != std::string_view::npos && kv.rfind("HAN_", 0) == 0) env.emplace(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return env;
}

}  // namespace

std::string default_gateway_config_path() { return std::string(HAN_CONFIG_DIR) + "/gateway.toml"; }

Result<GatewayConfig> parse_gateway_config(std::string_view toml_text, const std::map<std::string, std::string>& env,
                                           std::string_view source) {
  toml::table doc;
  try {
    doc = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ": " << e.description();
    return make_error("config_invalid", msg.str());
  }
  GatewayConfig c;
  if (auto s = apply_file(doc, c, source); !s) return s.error();
  if (auto s = apply_env(env, c); !s) return s.error();
  if (auto s = check_gateway_config(c); !s) return s.error();
  return c;
}

Result<GatewayConfig> load_gateway_config(const std::string& path) {
  const std::string file = path.empty() ? default_gateway_config_path() : path;
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error("config_invalid", "cannot read " + file, "config");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_gateway_config(text.str(), process_env(), file);
}

}  // namespace han::gateway
