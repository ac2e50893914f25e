// The contracts of contracts_abi/: their committed solc ABI JSON (embedded at build time, so the gateway
// speaks exactly the committed interface) and the functions and events the gateway uses.
//
// Error codes: unknown_contract, unknown_abi_entry.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "han/eip712/abi.h"

namespace han::chain {

/// "ProofRegistry", "VeHanVault", "MotionCreditManager", "EligibilityRegistry" or "RewardVault".
Result<nlohmann::json> contract_abi(std::string_view contract);
Result<abi::Function> contract_function(std::string_view contract, std::string_view name);
Result<abi::Event> contract_event(std::string_view contract, std::string_view name);
/// The constructor's inputs (empty when it has none).
Result<std::vector<abi::AbiType>> constructor_inputs(std::string_view contract);

}  // namespace han::chain
