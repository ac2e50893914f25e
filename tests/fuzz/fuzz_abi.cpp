// libFuzzer target: Solidity ABI type parsing and strict decoding. Input: a type list (text up to the first
// newline, e.g. "(uint256,bytes[])") then the data. Invariants: no crash or sanitizer report; whatever
// decodes re-encodes, and the re-encoding decodes to the same values.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "han/eip712/abi.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto nl = all.find('\n');
  if (nl == std::string_view::npos || nl > 256) return 0;
  auto type = han::abi::AbiType::parse(all.substr(0, nl));
  if (!type) return 0;
  const std::vector<han::abi::AbiType> types =
      type->kind == han::abi::AbiType::Kind::kTuple ? type->components : std::vector{*type};
  const auto* body = data + nl + 1;
  auto values = han::abi::decode(types, han::ByteView(body, size - nl - 1));
  if (!values) return 0;
  auto encoded = han::abi::encode(types, *values);
  if (!encoded) __builtin_trap();
  auto again = han::abi::decode(types, *encoded);
  if (!again || *again != *values) __builtin_trap();
  return 0;
}
