#include "han/chain/contracts.h"

#include "contract_abis.h"

namespace han::chain {

using nlohmann::json;

Result<json> contract_abi(std::string_view contract) {
  for (const auto& [name, text] : kContractAbis) {
    if (name == contract) return json::parse(text);
  }
  return make_error("unknown_contract", "no committed ABI for " + std::string(contract), "contract");
}

namespace {
Result<json> entry(std::string_view contract, std::string_view type, std::string_view name) {
  auto abi = contract_abi(contract);
  if (!abi) return abi.error();
  for (const auto& e : *abi) {
    if (e.value("type", "") == type && (name.empty() || e.value("name", "") == name)) return e;
  }
  return make_error("unknown_abi_entry", std::string(contract) + " has no " + std::string(type) + " " +
                                             std::string(name), "contract");
}
}  // namespace

Result<abi::Function> contract_function(std::string_view contract, std::string_view name) {
  auto e = entry(contract, "function", name);
  if (!e) return e.error();
  return abi::Function::from_json(*e);
}

Result<abi::Event> contract_event(std::string_view contract, std::string_view name) {
  auto e = entry(contract, "event", name);
  if (!e) return e.error();
  return abi::Event::from_json(*e);
}

Result<std::vector<abi::AbiType>> constructor_inputs(std::string_view contract) {
  auto e = entry(contract, "constructor", "");
  if (!e) return std::vector<abi::AbiType>{};
  json as_function = *e;
  as_function["type"] = "function";
  as_function["name"] = "constructor";
  auto f = abi::Function::from_json(as_function);
  if (!f) return f.error();
  return f->inputs;
}

}  // namespace han::chain
