// RpcClient::call and the typed eth_ methods over it.
#include "han/eip712/json_strict.h"
#include "han/chain/rpc_client.h"

#include "json_codec.h"

namespace han::chain {

using nlohmann::json;

namespace {
// Revert data is `data` (geth, anvil) or `data.data` (hardhat); anything else is no data.
Bytes revert_data(const json& err) {
  if (!err.is_object() || !err.contains("data")) return {};
  const json* d = &err["data"];
  if (d->is_object() && d->contains("data")) d = &(*d)["data"];
  if (!d->is_string()) return {};
  auto bytes = from_hex(d->get<std::string>());
  return bytes ? std::move(*bytes) : Bytes{};
}
}  // namespace

Result<json> RpcClient::call(const std::string& method, const json& params) {
  last_error_data_.clear();
  const std::uint64_t id = next_id_++;
  const json request = {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}};
  auto body = post(request.dump());
  if (!body) return body.error();
  const json answer = eip712::parse_peer_json(*body);
  if (answer.is_discarded() || !answer.is_object() || answer.value("id", json()) != json(id))
    return make_error("rpc_bad_response", method + ": not a JSON-RPC answer to this request", "rpc");
  if (auto err = answer.find("error"); err != answer.end()) {
    last_error_data_ = revert_data(*err);
    const std::string message = err->is_object() ? err->value("message", std::string("error")) : err->dump();
    return make_error("rpc_error", method + ": " + message, "rpc");
  }
  if (!answer.contains("result")) return make_error("rpc_bad_response", method + ": no result", "rpc");
  return answer["result"];
}

Result<uint256> RpcClient::chain_id() {
  auto r = call("eth_chainId", json::array());
  if (!r) return r.error();
  return parse_quantity(*r, "eth_chainId");
}

Result<std::uint64_t> RpcClient::block_number() {
  auto r = call("eth_blockNumber", json::array());
  if (!r) return r.error();
  return parse_quantity_u64(*r, "eth_blockNumber");
}

Result<std::uint64_t> RpcClient::transaction_count(const Address& who, const std::string& block) {
  auto r = call("eth_getTransactionCount", json::array({to_hex(who.bytes), block}));
  if (!r) return r.error();
  return parse_quantity_u64(*r, "eth_getTransactionCount");
}

Result<FeeHistory> RpcClient::fee_history(unsigned blocks, double percentile) {
  auto r = call("eth_feeHistory", json::array({to_quantity(blocks), "latest", json::array({percentile})}));
  if (!r) return r.error();
  if (!r->is_object() || !(*r)["baseFeePerGas"].is_array() || (*r)["baseFeePerGas"].empty())
    return make_error("rpc_bad_response", "eth_feeHistory: no baseFeePerGas", "rpc");
  FeeHistory h;
  auto next = parse_quantity((*r)["baseFeePerGas"].back(), "baseFeePerGas");
  if (!next) return next.error();
  h.next_base_fee = *next;
  for (const auto& row : r->value("reward", json::array())) {
    if (!row.is_array() || row.empty()) continue;
    auto tip = parse_quantity(row[0], "reward");
    if (!tip) return tip.error();
    h.priority_fees.push_back(*tip);
  }
  return h;
}

Result<std::uint64_t> RpcClient::estimate_gas(const CallRequest& request) {
  auto r = call("eth_estimateGas", json::array({call_json(request)}));
  if (!r) return r.error();
  return parse_quantity_u64(*r, "eth_estimateGas");
}

Result<Bytes32> RpcClient::send_raw_transaction(ByteView raw) {
  auto r = call("eth_sendRawTransaction", json::array({to_hex(raw)}));
  if (!r) return r.error();
  if (!r->is_string()) return make_error("rpc_bad_response", "eth_sendRawTransaction: no hash", "rpc");
  auto h = Bytes32::from_hex(r->get<std::string>());
  if (!h) return make_error("rpc_bad_response", "eth_sendRawTransaction: bad hash", "rpc");
  return *h;
}

Result<std::optional<Receipt>> RpcClient::transaction_receipt(const Bytes32& tx_hash) {
  auto r = call("eth_getTransactionReceipt", json::array({tx_hash.hex()}));
  if (!r) return r.error();
  if (r->is_null()) return std::optional<Receipt>();
  auto receipt = parse_receipt(*r);
  if (!receipt) return receipt.error();
  return std::optional<Receipt>(std::move(*receipt));
}

Result<std::vector<Log>> RpcClient::get_logs(const LogFilter& filter) {
  auto r = call("eth_getLogs", json::array({filter_json(filter)}));
  if (!r) return r.error();
  if (!r->is_array()) return make_error("rpc_bad_response", "eth_getLogs: not an array", "rpc");
  std::vector<Log> logs;
  for (const auto& j : *r) {
    auto log = parse_log(j);
    if (!log) return log.error();
    logs.push_back(std::move(*log));
  }
  return logs;
}

Result<Bytes> RpcClient::eth_call(const CallRequest& request) {
  auto r = call("eth_call", json::array({call_json(request), "latest"}));
  if (!r) return r.error();
  if (!r->is_string()) return make_error("rpc_bad_response", "eth_call: no data", "rpc");
  auto data = from_hex(r->get<std::string>());
  if (!data) return make_error("rpc_bad_response", "eth_call: bad data", "rpc");
  return *data;
}

}  // namespace han::chain
