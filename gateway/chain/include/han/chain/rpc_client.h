// Ethereum JSON-RPC over HTTP (Boost.Beast), one short-lived connection per call, every call bounded by a
// timeout. Library code: bad answers and unreachable nodes are Errors, never exceptions.
//
// Error codes: invalid_rpc_url, rpc_unreachable (connect/send/receive failed or timed out), rpc_http_status,
// rpc_bad_response (not JSON-RPC 2.0, or a result of the wrong shape), rpc_error (the node's error object:
// detail is its message; `data` of a revert is kept in RpcClient::last_error_data()).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"
#include "han/eip712/uint256.h"

namespace han::chain {

/// A log entry as eth_getLogs returns it.
struct Log {
  Address address;
  std::vector<Bytes32> topics;
  Bytes data;
  std::uint64_t block_number = 0;
  Bytes32 block_hash;
  Bytes32 transaction_hash;
  std::uint64_t log_index = 0;
  bool removed = false;
};

struct Receipt {
  Bytes32 transaction_hash;
  std::uint64_t block_number = 0;
  Bytes32 block_hash;
  bool success = false;  ///< status 0x1
  std::uint64_t gas_used = 0;
  uint256 effective_gas_price = 0;
  std::optional<Address> contract_address;
  std::vector<Log> logs;
};

/// eth_feeHistory over the newest blocks: the next block's base fee and priority-fee samples.
struct FeeHistory {
  uint256 next_base_fee = 0;
  std::vector<uint256> priority_fees;  ///< one per block, at the requested percentile
};

struct LogFilter {
  std::vector<Address> addresses;
  std::vector<std::optional<Bytes32>> topics;  ///< position-wise; nullopt matches anything
  std::uint64_t from_block = 0;
  std::optional<std::uint64_t> to_block;  ///< nullopt: latest
};

struct CallRequest {
  std::optional<Address> from;
  std::optional<Address> to;
  Bytes data;
  uint256 value = 0;
};

class RpcClient {
 public:
  /// `url` is http://HOST:PORT[/PATH] (plain HTTP: a local node or a TLS-terminating proxy).
  static Result<RpcClient> connect(const std::string& url,
                                   std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

  /// One JSON-RPC request; the `result` member, or the node's error as `rpc_error`.
  Result<nlohmann::json> call(const std::string& method, const nlohmann::json& params);

  Result<uint256> chain_id();
  Result<std::uint64_t> block_number();
  /// `block` is "latest" or "pending".
  Result<std::uint64_t> transaction_count(const Address& who, const std::string& block);
  Result<FeeHistory> fee_history(unsigned blocks, double percentile);
  Result<std::uint64_t> estimate_gas(const CallRequest& request);
  /// eth_sendRawTransaction: the transaction hash the node reports.
  Result<Bytes32> send_raw_transaction(ByteView raw);
  /// nullopt while the transaction is unknown or not yet mined.
  Result<std::optional<Receipt>> transaction_receipt(const Bytes32& tx_hash);
  Result<std::vector<Log>> get_logs(const LogFilter& filter);
  /// eth_call at "latest": the return data, or `rpc_error` for a revert (revert data in last_error_data()).
  Result<Bytes> eth_call(const CallRequest& request);

  /// The `data` member of the last rpc_error (e.g. ABI-encoded revert reason), empty if none.
  const Bytes& last_error_data() const { return last_error_data_; }
  const std::string& url() const { return url_; }

 private:
  RpcClient(std::string url, std::string host, std::string port, std::string target,
            std::chrono::milliseconds timeout);
  Result<std::string> post(const std::string& body) const;

  std::string url_, host_, port_, target_;
  std::chrono::milliseconds timeout_;
  std::uint64_t next_id_ = 1;
  Bytes last_error_data_;
};

// Quantities and data as JSON-RPC writes them.
std::string to_quantity(const uint256& v);
Result<uint256> parse_quantity(const nlohmann::json& v, const std::string& field);
Result<std::uint64_t> parse_quantity_u64(const nlohmann::json& v, const std::string& field);
Result<Log> parse_log(const nlohmann::json& j);

}  // namespace han::chain
