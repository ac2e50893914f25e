#include "han/eip712/bytes.h"

#include <algorithm>
#include <cctype>

#include "han/eip712/hash.h"

namespace han {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool all_zero(ByteView b) {
  return std::all_of(b.begin(), b.end(), [](std::uint8_t x) { return x == 0; });
}

}  // namespace

std::string to_hex(ByteView bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out = "0x";
  out.reserve(2 + bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 0xf]);
  }
  return out;
}

Result<Bytes> from_hex(std::string_view hex) {
  // Lower-case 0x only: viem refuses 0X for bytesN and addresses, eth-sig-util for signatures, and for bytes
  // ethers and viem hash "0X…" differently, so a document using it has no single digest.
  if (!hex.starts_with("0x")) return make_error("invalid_hex", "hex string must start with 0x");
  hex.remove_prefix(2);
  if (hex.size() % 2 != 0) return make_error("invalid_hex", "hex string has an odd number of digits");
  Bytes out(hex.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    int hi = hex_value(hex[2 * i]);
    int lo = hex_value(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return make_error("invalid_hex", "non-hex digit in hex string");
    out[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  return out;
}

Result<Bytes> from_hex_exact(std::string_view hex, std::size_t size) {
  auto bytes = from_hex(hex);
  if (!bytes) return bytes;
  if (bytes->size() != size)
    return make_error("invalid_length",
                      "expected " + std::to_string(size) + " bytes, got " + std::to_string(bytes->size()));
  return bytes;
}

Result<Bytes32> Bytes32::from_hex(std::string_view hex) {
  auto bytes = from_hex_exact(hex, 32);
  if (!bytes) return bytes.error();
  return from_span(*bytes);
}

Bytes32 Bytes32::from_span(ByteView b) {
  Bytes32 out;
  std::copy_n(b.begin(), 32, out.bytes.begin());
  return out;
}

bool Bytes32::is_zero() const { return all_zero(bytes); }

Address Address::from_span(ByteView b) {
  Address out;
  std::copy_n(b.begin(), 20, out.bytes.begin());
  return out;
}

bool Address::is_zero() const { return all_zero(bytes); }

std::string Address::checksummed() const {
  std::string lower = to_hex(bytes).substr(2);
  Bytes32 h = keccak256(std::string_view(lower));
  std::string out = "0x";
  for (std::size_t i = 0; i < lower.size(); ++i) {
    std::uint8_t nibble = (i % 2 == 0) ? (h.bytes[i / 2] >> 4) : (h.bytes[i / 2] & 0xf);
    char c = lower[i];
    out.push_back((c >= 'a' && nibble >= 8) ? static_cast<char>(std::toupper(c)) : c);
  }
  return out;
}

Result<Address> Address::parse(std::string_view text) {
  auto bytes = from_hex_exact(text, 20);
  if (!bytes) return make_error("invalid_address", "address must be 0x followed by 40 hex digits");
  Address a = from_span(*bytes);
  std::string_view digits = text.substr(2);
  bool has_lower = std::any_of(digits.begin(), digits.end(), [](char c) { return c >= 'a' && c <= 'f'; });
  bool has_upper = std::any_of(digits.begin(), digits.end(), [](char c) { return c >= 'A' && c <= 'F'; });
  if (has_lower && has_upper && a.checksummed().substr(2) != digits)
    return make_error("invalid_address_checksum", "mixed-case address fails its EIP-55 checksum");
  return a;
}

}  // namespace han
