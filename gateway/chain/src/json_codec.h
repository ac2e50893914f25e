// Internal: JSON-RPC request objects and the parsing of receipts (quantities are 0x-hex without leading zeros).
#pragma once

#include <nlohmann/json.hpp>

#include "han/chain/rpc_client.h"

namespace han::chain {

nlohmann::json call_json(const CallRequest& request);
nlohmann::json filter_json(const LogFilter& filter);
Result<Receipt> parse_receipt(const nlohmann::json& j);

}  // namespace han::chain
