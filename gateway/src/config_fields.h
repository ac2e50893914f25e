// Internal: every key of config/gateway.toml, how it is read and where it goes in GatewayConfig.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "han/gateway/config.h"

namespace han::gateway::config_detail {

struct Field {
  std::string section;  ///< "" for top-level keys
  std::string key;
  bool text = false;    ///< takes a string (an environment value is then used as is, never parsed as TOML)
  /// Reads `node` into the config; errors name `name` ("section.key").
  std::function<Status(const toml::node& node, GatewayConfig& c, const std::string& name)> set;

  std::string name() const { return section.empty() ? key : section + "." + key; }
};

const std::vector<Field>& fields();
/// The sections of the file ("domain", "ledger", …).
const std::vector<std::string>& sections();

}  // namespace han::gateway::config_detail
