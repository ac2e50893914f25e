// Command-line numbers for the benchmark programs: a count that is not a whole number in range is a usage
// error (message, exit 2), never an uncaught std::stoul exception or a silent 0.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>

namespace han::bench {

/// `text` as a whole number in [min, max]; otherwise prints "PROGRAM: WHAT must be ..." and exits 2.
inline std::uint64_t count_arg(const char* program, const char* what, std::string_view text, std::uint64_t min = 1,
                               std::uint64_t max = std::numeric_limits<std::uint32_t>::max()) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || v < min || v > max) {
    std::fprintf(stderr, "%s: %s must be a whole number in [%llu, %llu], got '%.*s'\n", program, what,
                 static_cast<unsigned long long>(min), static_cast<unsigned long long>(max),
                 static_cast<int>(std::min<std::size_t>(text.size(), 40)), text.data());
    std::exit(2);
  }
  return v;
}

}  // namespace han::bench
