#include "typed_values.h"

#include <charconv>
#include <cmath>

#include "han/eip712/hash.h"
#include "han/eip712/uint256.h"

namespace han::eip712::detail {
namespace {

constexpr std::int64_t kMaxSafeInteger = 9007199254740991;  // 2^53 − 1, JavaScript's Number.MAX_SAFE_INTEGER
constexpr std::size_t kMaxIntegerText = 100;                // longer than any 256-bit value plus sign and zeros

Error value_error(std::string code, std::string detail, const std::string& path) {
  return make_error(std::move(code), std::move(detail), path);
}

// Parses "123", "-123", "0x7b", "-0x7b". Whitespace, '+', empty digits and other bases are refused.
std::optional<BigInt> parse_integer_text(std::string_view s) {
  bool negative = !s.empty() && s[0] == '-';
  if (negative) s.remove_prefix(1);
  bool hex = s.size() >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
  if (hex) s.remove_prefix(2);
  if (s.empty()) return std::nullopt;
  BigInt v = 0;
  for (char c : s) {
    int d = -1;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (hex && c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else if (hex && c >= 'A' && c <= 'F')
      d = c - 'A' + 10;
    if (d < 0) return std::nullopt;
    v = v * (hex ? 16 : 10) + d;
  }
  return negative ? BigInt(-v) : v;
}

// Decimal size suffix of uintN/intN/bytesN, without leading zeros.
std::optional<unsigned> parse_size(std::string_view digits) {
  if (digits.empty() || digits[0] == '0' || digits.size() > 3) return std::nullopt;
  unsigned n = 0;
  auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || p != digits.data() + digits.size()) return std::nullopt;
  return n;
}

}  // namespace

std::optional<AtomicType> parse_atomic(std::string_view type) {
  if (type == "bool") return AtomicType{AtomicKind::kBool};
  if (type == "address") return AtomicType{AtomicKind::kAddress};
  if (type == "string") return AtomicType{AtomicKind::kString};
  if (type == "bytes") return AtomicType{AtomicKind::kBytes};
  auto sized = [&](std::string_view prefix) -> std::optional<unsigned> {
    if (!type.starts_with(prefix)) return std::nullopt;
    return parse_size(type.substr(prefix.size()));
  };
  if (auto n = sized("bytes"); n && *n <= 32) return AtomicType{AtomicKind::kFixedBytes, *n};
  if (auto n = sized("uint"); n && *n % 8 == 0 && *n <= 256) return AtomicType{AtomicKind::kUint, *n};
  if (auto n = sized("int"); n && *n % 8 == 0 && *n <= 256) return AtomicType{AtomicKind::kInt, *n};
  return std::nullopt;
}

Result<BigInt> parse_integer(const nlohmann::json& value, const std::string& path) {
  if (value.is_number_integer()) {
    bool in_range = value.is_number_unsigned()
                        ? value.get<std::uint64_t>() <= std::uint64_t(kMaxSafeInteger)
                        : value.get<std::int64_t>() >= -kMaxSafeInteger && value.get<std::int64_t>() <= kMaxSafeInteger;
    if (!in_range)
      return value_error("invalid_value", "integer beyond 2^53-1 must be given as a decimal or hex string", path);
    return value.is_number_unsigned() ? BigInt(value.get<std::uint64_t>()) : BigInt(value.get<std::int64_t>());
  }
  if (value.is_number_float()) {
    double d = value.get<double>();
    if (!std::isfinite(d) || std::trunc(d) != d || std::fabs(d) > double(kMaxSafeInteger))
      return value_error("invalid_value", "number is not a safe integer", path);
    return BigInt(static_cast<std::int64_t>(d));
  }
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    auto v = s.size() <= kMaxIntegerText ? parse_integer_text(s) : std::nullopt;
    if (!v) return value_error("invalid_value", "integer string must be decimal or 0x-hex", path);
    return *v;
  }
  return value_error("invalid_value", "expected an integer (number or string)", path);
}

Status check_integer_range(const BigInt& v, unsigned bits, bool is_signed, const std::string& path) {
  BigInt lo = is_signed ? -(BigInt(1) << (bits - 1)) : BigInt(0);
  BigInt hi = is_signed ? (BigInt(1) << (bits - 1)) - 1 : (BigInt(1) << bits) - 1;
  if (v < lo || v > hi)
    return value_error("out_of_range",
                       "value out of range for " + std::string(is_signed ? "int" : "uint") + std::to_string(bits),
                       path);
  return ok_status();
}

Bytes32 integer_word(const BigInt& v) {
  BigInt m = v < 0 ? (BigInt(1) << 256) + v : v;
  return to_be32(static_cast<uint256>(m));
}

Result<Bytes> parse_fixed_bytes(const nlohmann::json& value, std::size_t size, const std::string& path) {
  if (!value.is_string()) return value_error("invalid_value", "expected a 0x-hex string", path);
  auto bytes = from_hex(value.get_ref<const std::string&>());
  if (!bytes) return value_error(bytes.error().code, bytes.error().detail, path);
  if (bytes->size() != size)
    return value_error("invalid_length",
                       "expected " + std::to_string(size) + " bytes, got " + std::to_string(bytes->size()), path);
  return bytes;
}

Result<Address> parse_address_field(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) return value_error("invalid_address", "expected an address string", path);
  auto a = Address::parse(value.get_ref<const std::string&>());
  if (!a) return value_error(a.error().code, a.error().detail, path);
  return a;
}

Result<Bytes32> encode_atomic(const AtomicType& type, const nlohmann::json& value, const std::string& path) {
  switch (type.kind) {
    case AtomicKind::kBool: {
      if (!value.is_boolean()) return value_error("invalid_value", "expected true or false", path);
      Bytes32 w;
      w.bytes[31] = value.get<bool>() ? 1 : 0;
      return w;
    }
    case AtomicKind::kAddress: {
      auto a = parse_address_field(value, path);
      if (!a) return a.error();
      Bytes32 w;
      std::copy(a->bytes.begin(), a->bytes.end(), w.bytes.begin() + 12);
      return w;
    }
    case AtomicKind::kString:
      if (!value.is_string()) return value_error("invalid_value", "expected a string", path);
      return keccak256(std::string_view(value.get_ref<const std::string&>()));
    case AtomicKind::kBytes: {
      if (!value.is_string()) return value_error("invalid_value", "expected a 0x-hex string", path);
      auto bytes = from_hex(value.get_ref<const std::string&>());
      if (!bytes) return value_error(bytes.error().code, bytes.error().detail, path);
      return keccak256(*bytes);
    }
    case AtomicKind::kFixedBytes: {
      auto bytes = parse_fixed_bytes(value, type.size, path);
      if (!bytes) return bytes.error();
      Bytes32 w;  // bytesN is left-aligned, zero-padded on the right
      std::copy(bytes->begin(), bytes->end(), w.bytes.begin());
      return w;
    }
    case AtomicKind::kUint:
    case AtomicKind::kInt: {
      auto v = parse_integer(value, path);
      if (!v) return v.error();
      if (auto st = check_integer_range(*v, type.size, type.kind == AtomicKind::kInt, path); !st) return st.error();
      return integer_word(*v);
    }
  }
  return value_error("invalid_type", "unknown atomic type", path);
}

Result<std::uint64_t> parse_uint_field(const nlohmann::json& value, unsigned bits, const std::string& path) {
  auto v = parse_integer(value, path);
  if (!v) return v.error();
  if (auto st = check_integer_range(*v, bits, false, path); !st) return st.error();
  return static_cast<std::uint64_t>(*v);
}

nlohmann::json uint_json(const BigInt& v) {
  if (v <= kMaxSafeInteger) return static_cast<std::uint64_t>(v);
  return v.str();
}

}  // namespace han::eip712::detail
