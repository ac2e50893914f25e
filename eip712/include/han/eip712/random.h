// Cryptographically secure random bytes from the OS (OpenSSL RAND_bytes). Throws only if the OS source fails.
#pragma once

#include <cstdint>
#include <span>

namespace han {

void random_bytes(std::span<std::uint8_t> out);

}  // namespace han
