// Internal: a fixed buffer for a secret read from a file or the terminal, wiped when it goes out of scope.
#pragma once

#include <array>
#include <string_view>

#include "han/eip712/secp256k1.h"

namespace han::gateway {

struct ScratchBuffer {
  std::array<char, 4096> b{};
  std::size_t n = 0;
  ~ScratchBuffer() { secure_wipe(b.data(), b.size()); }
  std::string_view view() const { return {b.data(), n}; }
};

/// Without one trailing "\n" or "\r\n".
inline std::string_view strip_newline(std::string_view s) {
  if (!s.empty() && s.back() == '\n') s.remove_suffix(1);
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

}  // namespace han::gateway
