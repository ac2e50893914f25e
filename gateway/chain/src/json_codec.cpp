#include "json_codec.h"

namespace han::chain {

using nlohmann::json;

namespace {

Error bad(const std::string& field, const std::string& why) {
  return make_error("rpc_bad_response", field + ": " + why, field);
}

Result<Bytes32> parse_b32(const json& v, const std::string& field) {
  if (!v.is_string()) return bad(field, "not a string");
  auto b = Bytes32::from_hex(v.get<std::string>());
  if (!b) return bad(field, "not 32 bytes of hex");
  return *b;
}

Result<Address> parse_addr(const json& v, const std::string& field) {
  if (!v.is_string()) return bad(field, "not a string");
  auto b = from_hex_exact(v.get<std::string>(), 20);
  if (!b) return bad(field, "not an address");
  return Address::from_span(*b);
}

}  // namespace

std::string to_quantity(const uint256& v) {
  if (v == 0) return "0x0";
  std::string hex = to_hex(ByteView(to_be32(v).bytes));
  const auto first = hex.find_first_not_of('0', 2);
  return "0x" + hex.substr(first);
}

Result<uint256> parse_quantity(const json& v, const std::string& field) {
  if (!v.is_string()) return bad(field, "quantity is not a string");
  const std::string s = v.get<std::string>();
  if (!s.starts_with("0x") || s.size() < 3 || s.size() > 66) return bad(field, "malformed quantity");
  uint256 out = 0;
  for (char c : s.substr(2)) {
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    if (d < 0) return bad(field, "malformed quantity");
    out = (out << 4) | d;
  }
  return out;
}

Result<std::uint64_t> parse_quantity_u64(const json& v, const std::string& field) {
  auto q = parse_quantity(v, field);
  if (!q) return q.error();
  if (*q > std::numeric_limits<std::uint64_t>::max()) return bad(field, "quantity beyond 64 bits");
  return static_cast<std::uint64_t>(*q);
}

json call_json(const CallRequest& r) {
  json j = {{"data", to_hex(r.data)}};
  if (r.from) j["from"] = to_hex(r.from->bytes);
  if (r.to) j["to"] = to_hex(r.to->bytes);
  if (r.value != 0) j["value"] = to_quantity(r.value);
  return j;
}

json filter_json(const LogFilter& f) {
  json addresses = json::array();
  for (const auto& a : f.addresses) addresses.push_back(to_hex(a.bytes));
  json topics = json::array();
  for (const auto& t : f.topics) topics.push_back(t ? json(t->hex()) : json(nullptr));
  return {{"address", addresses}, {"topics", topics}, {"fromBlock", to_quantity(f.from_block)},
          {"toBlock", f.to_block ? json(to_quantity(*f.to_block)) : json("latest")}};
}

Result<Log> parse_log(const json& j) {
  if (!j.is_object()) return bad("log", "not an object");
  Log log;
  auto addr = parse_addr(j.value("address", json()), "log.address");
  auto block = parse_quantity_u64(j.value("blockNumber", json()), "log.blockNumber");
  auto bhash = parse_b32(j.value("blockHash", json()), "log.blockHash");
  auto txh = parse_b32(j.value("transactionHash", json()), "log.transactionHash");
  auto index = parse_quantity_u64(j.value("logIndex", json()), "log.logIndex");
  auto data = from_hex(j.value("data", std::string()));
  if (!addr) return addr.error();
  if (!block) return block.error();
  if (!bhash) return bhash.error();
  if (!txh) return txh.error();
  if (!index) return index.error();
  if (!data) return bad("log.data", "not hex");
  log.address = *addr;
  log.block_number = *block;
  log.block_hash = *bhash;
  log.transaction_hash = *txh;
  log.log_index = *index;
  log.data = std::move(*data);
  log.removed = j.value("removed", false);
  for (const auto& t : j.value("topics", json::array())) {
    auto topic = parse_b32(t, "log.topics");
    if (!topic) return topic.error();
    log.topics.push_back(*topic);
  }
  return log;
}

Result<Receipt> parse_receipt(const json& j) {
  if (!j.is_object()) return bad("receipt", "not an object");
  Receipt r;
  auto txh = parse_b32(j.value("transactionHash", json()), "receipt.transactionHash");
  auto block = parse_quantity_u64(j.value("blockNumber", json()), "receipt.blockNumber");
  auto bhash = parse_b32(j.value("blockHash", json()), "receipt.blockHash");
  auto status = parse_quantity_u64(j.value("status", json()), "receipt.status");
  auto gas = parse_quantity_u64(j.value("gasUsed", json()), "receipt.gasUsed");
  if (!txh) return txh.error();
  if (!block) return block.error();
  if (!bhash) return bhash.error();
  if (!status) return status.error();
  if (!gas) return gas.error();
  r.transaction_hash = *txh;
  r.block_number = *block;
  r.block_hash = *bhash;
  r.success = *status == 1;
  r.gas_used = *gas;
  if (j.contains("effectiveGasPrice")) {
    auto price = parse_quantity(j["effectiveGasPrice"], "receipt.effectiveGasPrice");
    if (!price) return price.error();
    r.effective_gas_price = *price;
  }
  if (j.contains("contractAddress") && !j["contractAddress"].is_null()) {
    auto ca = parse_addr(j["contractAddress"], "receipt.contractAddress");
    if (!ca) return ca.error();
    r.contract_address = *ca;
  }
  for (const auto& l : j.value("logs", json::array())) {
    auto log = parse_log(l);
    if (!log) return log.error();
    r.logs.push_back(std::move(*log));
  }
  return r;
}

}  // namespace han::chain
