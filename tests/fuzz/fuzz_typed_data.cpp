// libFuzzer target: strict JSON + the generic EIP-712 encoder. Invariants: no crash or sanitizer report;
// what the strict reader accepts, nlohmann's own parser reads to the same document; hashing is
// deterministic.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "han/eip712/json_strict.h"
#include "han/eip712/typed_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto doc = han::eip712::parse_json_strict(text);
  if (!doc) return 0;
  if (nlohmann::json::parse(text, nullptr, false) != *doc) __builtin_trap();
  auto a = han::eip712::hash_typed_data(*doc);
  auto b = han::eip712::hash_typed_data(*doc);
  if (a.ok() != b.ok() || (a.ok() && a->digest != b->digest)) __builtin_trap();
  return 0;
}
