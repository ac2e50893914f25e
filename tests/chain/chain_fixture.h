// One hardhat node and one deployment of the contracts for a whole test suite, everything sent with the
// library's own EIP-1559 transactions (gateway/chain). Keys are generated per run; accounts are funded with
// hardhat_setBalance, so no key is written anywhere.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>

#include "han/chain/contracts.h"
#include "han/chain/rpc_client.h"
#include "han/chain/sender.h"
#include "hardhat_node.h"

namespace han::test {

inline Bytes read_bytecode(const std::string& name) {
  std::ifstream in(std::string(HAN_SOURCE_DIR) + "/contracts_abi/" + name + ".bin");
  std::string hex;
  in >> hex;
  return from_hex(hex).value();
}

inline void fund(chain::RpcClient& rpc, const Address& who) {
  auto r = rpc.call("hardhat_setBalance", {to_hex(who.bytes), "0x3635C9ADC5DEA00000"});  // 1000 ETH
  ASSERT_TRUE(r.ok()) << r.error().detail;
}

inline void mine(chain::RpcClient& rpc, unsigned blocks = 1) {
  for (unsigned i = 0; i < blocks; ++i) ASSERT_TRUE(rpc.call("evm_mine", nlohmann::json::array()).ok());
}

/// The latest block's timestamp.
inline std::uint64_t block_time(chain::RpcClient& rpc) {
  auto block = rpc.call("eth_getBlockByNumber", {"latest", false});
  EXPECT_TRUE(block.ok());
  return block.ok() ? chain::parse_quantity_u64((*block)["timestamp"], "timestamp").value() : 0;
}

inline void set_automine(chain::RpcClient& rpc, bool on) {
  ASSERT_TRUE(rpc.call("evm_setAutomine", {on}).ok());
}

/// Deploys `name` (contracts_abi/<name>.bin, test/ for the test token) with ABI-encoded constructor args.
inline Address deploy(chain::RpcClient& rpc, const PrivateKey& key, const std::string& name,
                      const std::vector<abi::AbiValue>& args = {}, const std::vector<abi::AbiType>& types = {}) {
  Bytes code = read_bytecode(name);
  EXPECT_FALSE(code.empty()) << name;
  if (!args.empty()) append(code, abi::encode(types, args).value());
  auto receipt = chain::send_and_wait(rpc, key, {std::nullopt, code, 0});
  EXPECT_TRUE(receipt.ok()) << name << ": " << (receipt.ok() ? "" : receipt.error().detail);
  if (!receipt.ok() || !receipt->contract_address) return Address{};
  return *receipt->contract_address;
}

/// Calls `contract.function(args)` from `key` and waits for a successful receipt.
inline chain::Receipt transact(chain::RpcClient& rpc, const PrivateKey& key, const Address& to,
                               std::string_view contract, std::string_view function,
                               const std::vector<abi::AbiValue>& args) {
  auto f = chain::contract_function(contract, function);
  EXPECT_TRUE(f.ok()) << function;
  auto data = f->encode_call(args);
  EXPECT_TRUE(data.ok()) << function << ": " << (data.ok() ? "" : data.error().detail);
  auto receipt = chain::send_and_wait(rpc, key, {to, *data, 0});
  EXPECT_TRUE(receipt.ok()) << function << ": " << (receipt.ok() ? "" : receipt.error().detail);
  return receipt.ok() ? *receipt : chain::Receipt{};
}

/// The same for a function given by its signature text (the test token has no committed ABI entry).
inline chain::Receipt transact_sig(chain::RpcClient& rpc, const PrivateKey& key, const Address& to,
                                   std::string_view signature, const std::vector<abi::AbiValue>& args) {
  auto f = abi::Function::parse_signature(signature).value();
  auto receipt = chain::send_and_wait(rpc, key, {to, f.encode_call(args).value(), 0});
  EXPECT_TRUE(receipt.ok()) << signature << ": " << (receipt.ok() ? "" : receipt.error().detail);
  return receipt.ok() ? *receipt : chain::Receipt{};
}

/// Starts `args` as a child process with stdout and stderr into `out_file`.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& out_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    FILE* f = std::fopen(out_file.c_str(), "w");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

/// The exit code, or 128 + signal.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline abi::AbiValue uint_v(std::uint64_t v) { return abi::AbiValue::integer(abi::Int(v)); }
inline abi::AbiValue uint_v(const uint256& v) { return abi::AbiValue::integer(abi::Int(v)); }
inline abi::AbiValue addr_v(const Address& a) { return abi::AbiValue::address(a); }

}  // namespace han::test
