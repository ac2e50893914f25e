#include "type_set.h"

#include <algorithm>
#include <cctype>

#include "han/eip712/hash.h"
#include "typed_values.h"

namespace han::eip712::detail {
namespace {

// Deep enough for any real document; bounds recursion on hostile input.
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxFixedArrayLength = 1u << 20;
// Far above any real document; they keep every step of the encoding linear-time and small on hostile input.
constexpr std::size_t kMaxStructs = 256;
constexpr std::size_t kMaxFields = 256;
constexpr std::size_t kMaxTypeLength = 256;  // a type string such as `Foo[2][]`
constexpr std::size_t kMaxNameLength = 256;  // a struct or field name

bool is_identifier(const std::string& s) {
  auto head = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$'; };
  auto tail = [&](char c) { return head(c) || std::isdigit(static_cast<unsigned char>(c)); };
  return !s.empty() && head(s[0]) && std::all_of(s.begin() + 1, s.end(), tail);
}

struct ViewSplit {
  std::string_view element;
  std::optional<std::size_t> length;
};

// `T[n]` / `T[]` as views into `type`; nullopt when `type` is not a well-formed array type.
std::optional<ViewSplit> split_view(std::string_view type) {
  if (type.empty() || type.back() != ']') return std::nullopt;
  const auto open = type.rfind('[');
  if (open == std::string_view::npos || open == 0) return std::nullopt;
  const std::string_view digits = type.substr(open + 1, type.size() - open - 2);
  ViewSplit out{type.substr(0, open), std::nullopt};
  if (digits.empty()) return out;
  if (digits[0] == '0' || digits.size() > 7 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  std::size_t n = 0;
  for (char c : digits) n = n * 10 + static_cast<std::size_t>(c - '0');
  if (n > kMaxFixedArrayLength) return std::nullopt;
  out.length = n;
  return out;
}

// Strips every array suffix: `Foo[2][]` → `Foo`. Views only: hostile types have thousands of suffixes,
// and copying the type per suffix made this quadratic.
std::string base_type(const std::string& type) {
  std::string_view t = type;
  while (auto split = split_view(t)) t = split->element;
  return std::string(t);
}

Error type_error(std::string code, std::string detail, std::string field) {
  return make_error(std::move(code), std::move(detail), std::move(field));
}

Result<std::vector<FieldDef>> parse_fields(const std::string& name, const nlohmann::json& list) {
  const std::string where = "types." + name;
  if (!list.is_array()) return type_error("invalid_type", "a type must be an array of {name, type}", where);
  if (list.size() > kMaxFields)
    return type_error("too_many_fields", "a struct has at most " + std::to_string(kMaxFields) + " fields", where);
  std::vector<FieldDef> fields;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& f = list[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!f.is_object() || f.size() != 2 || !f.contains("name") || !f.contains("type") || !f["name"].is_string() ||
        !f["type"].is_string())
      return type_error("invalid_type", "a field must be exactly {\"name\": string, \"type\": string}", at);
    FieldDef def{f["name"].get<std::string>(), f["type"].get<std::string>()};
    if (def.name.size() > kMaxNameLength || def.type.size() > kMaxTypeLength)
      return type_error("invalid_type", "field name or type longer than " + std::to_string(kMaxTypeLength), at);
    if (!is_identifier(def.name)) return type_error("invalid_type", "field name is not an identifier", at);
    if (!seen.insert(def.name).second)
      return type_error("invalid_type", "duplicate field name", where + "." + def.name);
    fields.push_back(std::move(def));
  }
  return fields;
}

}  // namespace

std::optional<ArraySplit> split_array(const std::string& type) {
  auto split = split_view(type);
  if (!split) return std::nullopt;
  return ArraySplit{std::string(split->element), split->length};
}

Result<TypeSet> TypeSet::parse(const nlohmann::json& types) {
  if (!types.is_object()) return type_error("invalid_typed_data", "types must be an object", "types");
  if (types.size() > kMaxStructs)
    return type_error("too_many_types", "at most " + std::to_string(kMaxStructs) + " struct types", "types");
  TypeSet set;
  for (const auto& [name, list] : types.items()) {
    if (name.size() > kMaxNameLength) return type_error("invalid_type", "struct name too long", "types");
    if (!is_identifier(name) || parse_atomic(name))
      return type_error("invalid_type", "struct name must be an identifier and not an atomic type", "types." + name);
    auto fields = parse_fields(name, list);
    if (!fields) return fields.error();
    auto& index = set.field_index_[name];
    for (std::size_t i = 0; i < fields->size(); ++i) index.emplace((*fields)[i].name, i);
    set.structs_.emplace(name, std::move(*fields));
  }
  for (const auto& [name, fields] : set.structs_) {
    for (const auto& f : fields) {
      const std::string at = "types." + name + "." + f.name;
      if (f.type.find_first_of(" \t\n()") != std::string::npos)
        return type_error("invalid_type", "malformed type", at);
      std::string base = base_type(f.type);
      if (base.find_first_of("[]") != std::string::npos)
        return type_error("invalid_type", "malformed array type", at);
      if (parse_atomic(base)) continue;
      if (base == "EIP712Domain") return type_error("invalid_type", "EIP712Domain cannot be a field type", at);
      if (!set.has(base)) return type_error("unknown_type", "type is not defined", at);
      set.deps_[name].insert(base);
    }
  }
  return set;
}

std::vector<std::string> TypeSet::names() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : structs_) out.push_back(name);
  return out;
}

std::set<std::string> TypeSet::reachable(const std::string& root) const {
  std::set<std::string> seen{root};
  std::vector<std::string> todo{root};
  while (!todo.empty()) {
    std::string name = todo.back();
    todo.pop_back();
    auto it = deps_.find(name);
    if (it == deps_.end()) continue;
    for (const auto& dep : it->second)
      if (seen.insert(dep).second) todo.push_back(dep);
  }
  return seen;
}

std::string TypeSet::encode_type(const std::string& root) const {
  auto signature = [&](const std::string& name) {
    std::string s = name + "(";
    const auto& fs = fields(name);
    for (std::size_t i = 0; i < fs.size(); ++i) s += (i ? "," : "") + fs[i].type + " " + fs[i].name;
    return s + ")";
  };
  std::string out = signature(root);
  for (const auto& dep : reachable(root))  // std::set iterates in sorted (byte-wise) order, as EIP-712 asks
    if (dep != root) out += signature(dep);
  return out;
}

Bytes32 TypeSet::type_hash(const std::string& name) const {
  auto it = type_hashes_.find(name);
  if (it != type_hashes_.end()) return it->second;
  Bytes32 h = keccak256(std::string_view(encode_type(name)));
  type_hashes_.emplace(name, h);
  return h;
}

Result<Bytes32> TypeSet::hash_struct(const std::string& name, const nlohmann::json& value, const std::string& path,
                                     int depth) const {
  if (!value.is_object()) return type_error("invalid_value", "expected an object of type " + name, path);
  const auto& fs = fields(name);
  const auto& index = field_index_.at(name);  // a lookup per key, not a scan of the fields
  for (const auto& [key, _] : value.items())
    if (!index.count(key)) return type_error("unknown_field", "field is not part of type " + name, path + "." + key);
  Bytes enc;
  enc.reserve(32 * (fs.size() + 1));
  append(enc, type_hash(name).view());
  for (const auto& f : fs) {
    const std::string at = path + "." + f.name;
    auto it = value.find(f.name);
    if (it == value.end()) return type_error("missing_field", "field of type " + f.type + " is missing", at);
    auto word = encode_value(f.type, *it, at, depth + 1);
    if (!word) return word.error();
    append(enc, word->view());
  }
  return keccak256(enc);
}

Result<Bytes32> TypeSet::encode_value(const std::string& type, const nlohmann::json& value, const std::string& path,
                                      int depth) const {
  if (depth > kMaxDepth) return type_error("too_deep", "value nests deeper than " + std::to_string(kMaxDepth), path);
  if (auto split = split_array(type)) {
    if (!value.is_array()) return type_error("invalid_value", "expected an array of " + split->element, path);
    if (split->length && value.size() != *split->length)
      return type_error("wrong_array_length",
                        "expected " + std::to_string(*split->length) + " elements, got " + std::to_string(value.size()),
                        path);
    Bytes enc;
    enc.reserve(32 * value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      auto word = encode_value(split->element, value[i], path + "[" + std::to_string(i) + "]", depth + 1);
      if (!word) return word.error();
      append(enc, word->view());
    }
    return keccak256(enc);
  }
  if (auto atomic = parse_atomic(type)) return encode_atomic(*atomic, value, path);
  return hash_struct(type, value, path, depth);
}

}  // namespace han::eip712::detail
