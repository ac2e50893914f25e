// libFuzzer target: strict RLP decoding. Invariant: decoding is canonical, so whatever decodes
// re-encodes to exactly the input.
#include <cstddef>
#include <cstdint>

#include "han/eip712/rlp.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto item = han::rlp::decode(han::ByteView(data, size));
  if (!item) return 0;
  const han::Bytes again = han::rlp::encode(*item);
  if (again.size() != size || !std::equal(again.begin(), again.end(), data)) __builtin_trap();
  return 0;
}
