#include <algorithm>
#include <cctype>
#include <charconv>

#include "han/eip712/abi.h"

namespace han::abi {
namespace {

using Kind = AbiType::Kind;
constexpr std::size_t kMaxStaticBytes = 1u << 24;  // a static type's encoded size: bounds every size product

Error type_error(const std::string& detail, std::string_view text) {
  return make_error("invalid_abi_type", detail + ": \"" + std::string(text) + "\"");
}

std::optional<unsigned> size_suffix(std::string_view s) {
  if (s.empty()) return std::nullopt;
  if (s[0] == '0' || s.size() > 3) return std::nullopt;
  unsigned n = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return n;
}

AbiType make(Kind kind, unsigned size = 256) {
  AbiType t;
  t.kind = kind;
  t.size = size;
  return t;
}

std::optional<AbiType> elementary(std::string_view s) {
  if (s == "address") return make(Kind::kAddress);
  if (s == "bool") return make(Kind::kBool);
  if (s == "string") return make(Kind::kString);
  if (s == "bytes") return make(Kind::kBytes);
  if (s == "uint") return make(Kind::kUint);  // Solidity aliases; canonical() writes uint256/int256
  if (s == "int") return make(Kind::kInt);
  for (auto [prefix, kind] :
       {std::pair{std::string_view("uint"), Kind::kUint}, std::pair{std::string_view("int"), Kind::kInt},
        std::pair{std::string_view("bytes"), Kind::kFixedBytes}}) {
    if (!s.starts_with(prefix)) continue;
    auto n = size_suffix(s.substr(prefix.size()));
    if (!n) return std::nullopt;
    bool ok = kind == Kind::kFixedBytes ? (*n >= 1 && *n <= 32) : (*n % 8 == 0 && *n >= 8 && *n <= 256);
    if (!ok) return std::nullopt;
    return make(kind, *n);
  }
  return std::nullopt;
}

// Recursive-descent parser over the canonical type grammar: base ('[' digits? ']')*.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Result<AbiType> parse_all() {
    auto t = parse_type(0);
    if (!t) return t;
    if (pos_ != text_.size()) return type_error("trailing characters in type", text_);
    return t;
  }

 private:
  Result<AbiType> parse_type(int depth) {
    if (depth > 32) return type_error("type nests too deeply", text_);
    auto base = pos_ < text_.size() && text_[pos_] == '(' ? parse_tuple(depth) : parse_elementary();
    if (!base) return base;
    return parse_suffixes(std::move(*base));
  }

  Result<AbiType> parse_tuple(int depth) {
    AbiType t;
    t.kind = Kind::kTuple;
    ++pos_;  // '('
    if (pos_ < text_.size() && text_[pos_] == ')') {
      // `()` is an empty parameter list, not a type: nested, or as an array element, it has no size, and
      // an array of it would decode any count from no data.
      if (depth > 0) return type_error("an empty tuple is not a type", text_);
      return ++pos_, t;
    }
    while (true) {
      auto member = parse_type(depth + 1);
      if (!member) return member;
      t.components.push_back(std::move(*member));
      if (pos_ >= text_.size()) return type_error("unterminated tuple", text_);
      char c = text_[pos_++];
      if (c == ')') return t;
      if (c != ',') return type_error("expected ',' or ')' in tuple", text_);
    }
  }

  Result<AbiType> parse_elementary() {
    std::size_t start = pos_;
    while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    auto t = elementary(text_.substr(start, pos_ - start));
    if (!t) return type_error("unknown elementary type", text_.substr(start, pos_ - start));
    return *t;
  }

  Result<AbiType> parse_suffixes(AbiType t) {
    while (pos_ < text_.size() && text_[pos_] == '[') {
      std::size_t close = text_.find(']', pos_);
      if (close == std::string_view::npos) return type_error("unterminated array suffix", text_);
      std::string_view digits = text_.substr(pos_ + 1, close - pos_ - 1);
      if (t.kind == Kind::kTuple && t.components.empty()) return type_error("an empty tuple is not a type", text_);
      AbiType arr;
      arr.kind = Kind::kArray;
      if (!digits.empty()) {
        std::size_t n = 0;
        auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
        if (ec != std::errc() || p != digits.data() + digits.size() || n == 0 || digits[0] == '0' || n > (1u << 20))
          return type_error("bad fixed array length", text_);
        // Nested fixed arrays multiply: bound the static size so that no size computation can overflow.
        if (!t.is_dynamic() && t.static_size() > kMaxStaticBytes / n)
          return type_error("fixed array larger than 16 MiB", text_);
        arr.length = n;
      }
      arr.components.push_back(std::move(t));
      t = std::move(arr);
      pos_ = close + 1;
    }
    return t;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

Result<AbiType> AbiType::parse(std::string_view text) { return Parser(text).parse_all(); }

std::size_t AbiType::static_size() const {
  if (kind == Kind::kArray) return *length * components[0].static_size();
  if (kind == Kind::kTuple) {
    std::size_t n = 0;
    for (const auto& c : components) n += c.static_size();
    return n;
  }
  return 32;
}

Result<AbiType> AbiType::from_json(const nlohmann::json& param) {
  if (!param.is_object() || !param.contains("type") || !param["type"].is_string())
    return make_error("invalid_abi_type", "ABI parameter must have a string `type`");
  std::string type = param["type"].get<std::string>();
  if (!type.starts_with("tuple")) return parse(type);
  if (!param.contains("components") || !param["components"].is_array())
    return make_error("invalid_abi_type", "tuple parameter without components");
  std::string text = "(";
  std::vector<AbiType> members;
  std::vector<std::string> names;
  for (const auto& c : param["components"]) {
    auto member = from_json(c);
    if (!member) return member;
    text += (members.empty() ? "" : ",") + member->canonical();
    if (c.contains("name") && !c["name"].is_string())
      return make_error("invalid_abi_type", "tuple component `name` must be a string");
    names.push_back(c.contains("name") ? c["name"].get<std::string>() : std::string());
    members.push_back(std::move(*member));
  }
  auto parsed = parse(text + ")" + type.substr(5));  // validates the array suffixes after `tuple`
  if (!parsed) return parsed;
  // Re-attach the JSON members (with names) to the innermost tuple.
  AbiType* inner = &*parsed;
  while (inner->kind == Kind::kArray) inner = &inner->components[0];
  inner->components = std::move(members);
  inner->names = std::move(names);
  return parsed;
}

std::string AbiType::canonical() const {
  switch (kind) {
    case Kind::kUint: return "uint" + std::to_string(size);
    case Kind::kInt: return "int" + std::to_string(size);
    case Kind::kAddress: return "address";
    case Kind::kBool: return "bool";
    case Kind::kFixedBytes: return "bytes" + std::to_string(size);
    case Kind::kBytes: return "bytes";
    case Kind::kString: return "string";
    case Kind::kArray:
      return components[0].canonical() + "[" + (length ? std::to_string(*length) : std::string()) + "]";
    case Kind::kTuple: {
      std::string s = "(";
      for (std::size_t i = 0; i < components.size(); ++i) s += (i ? "," : "") + components[i].canonical();
      return s + ")";
    }
  }
  return {};
}

bool AbiType::is_dynamic() const {
  switch (kind) {
    case Kind::kBytes:
    case Kind::kString: return true;
    case Kind::kArray: return !length || components[0].is_dynamic();
    case Kind::kTuple:
      return std::any_of(components.begin(), components.end(), [](const AbiType& c) { return c.is_dynamic(); });
    default: return false;
  }
}

}  // namespace han::abi
