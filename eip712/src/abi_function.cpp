#include <algorithm>
#include <optional>

#include "han/eip712/abi.h"
#include "han/eip712/hash.h"

namespace han::abi {
namespace {

std::string join_canonical(const std::vector<AbiType>& types) {
  std::string s;
  for (std::size_t i = 0; i < types.size(); ++i) s += (i ? "," : "") + types[i].canonical();
  return s;
}

// entry[key] when it is absent or of the JSON type `is` accepts, else nullopt (the caller's invalid_abi_type):
// nlohmann's value() would throw type_error on {"indexed": 1}.
template <typename T>
std::optional<T> field_or(const nlohmann::json& entry, const char* key, T fallback,
                          bool (nlohmann::json::*is)() const) {
  if (!entry.contains(key)) return fallback;
  if (!(entry[key].*is)()) return std::nullopt;
  return entry[key].get<T>();
}

Result<std::vector<AbiType>> params_from_json(const nlohmann::json& entry, const char* key) {
  std::vector<AbiType> out;
  if (!entry.contains(key)) return out;
  if (!entry[key].is_array()) return make_error("invalid_abi_type", std::string(key) + " must be an array");
  for (const auto& p : entry[key]) {
    auto t = AbiType::from_json(p);
    if (!t) return t.error();
    out.push_back(std::move(*t));
  }
  return out;
}

bool is_identifier(std::string_view s) {
  auto ok = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$'; };
  return !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) && std::all_of(s.begin(), s.end(), ok);
}

}  // namespace

std::array<std::uint8_t, 4> selector(std::string_view signature) {
  Bytes32 h = keccak256(signature);
  return {h.bytes[0], h.bytes[1], h.bytes[2], h.bytes[3]};
}

Result<Function> Function::parse_signature(std::string_view signature) {
  auto open = signature.find('(');
  if (open == std::string_view::npos || !is_identifier(signature.substr(0, open)))
    return make_error("invalid_abi_type", "signature must look like name(type,…)");
  auto params = AbiType::parse(signature.substr(open));  // the argument list parses as a tuple type
  if (!params || params->kind != AbiType::Kind::kTuple)
    return make_error("invalid_abi_type", "malformed argument list in signature");
  return Function{std::string(signature.substr(0, open)), params->components, {}};
}

Result<Function> Function::from_json(const nlohmann::json& entry) {
  if (!entry.is_object() ||
      field_or<std::string>(entry, "type", "function", &nlohmann::json::is_string) != "function" ||
      !entry.contains("name") || !entry["name"].is_string())
    return make_error("invalid_abi_type", "not a function ABI entry");
  auto inputs = params_from_json(entry, "inputs");
  auto outputs = params_from_json(entry, "outputs");
  if (!inputs) return inputs.error();
  if (!outputs) return outputs.error();
  return Function{entry["name"].get<std::string>(), std::move(*inputs), std::move(*outputs)};
}

std::string Function::signature() const { return name + "(" + join_canonical(inputs) + ")"; }
std::array<std::uint8_t, 4> Function::selector() const { return abi::selector(signature()); }

Result<Bytes> Function::encode_call(const std::vector<AbiValue>& args) const {
  auto body = encode(inputs, args);
  if (!body) return body;
  auto sel = selector();
  Bytes out(sel.begin(), sel.end());
  append(out, *body);
  return out;
}

Result<std::vector<AbiValue>> Function::decode_call(ByteView calldata) const {
  auto sel = selector();
  if (calldata.size() < 4 || !std::equal(sel.begin(), sel.end(), calldata.begin()))
    return make_error("invalid_abi_data", "call data does not start with the selector of " + signature());
  return decode(inputs, calldata.subspan(4));
}

Result<std::vector<AbiValue>> Function::decode_output(ByteView data) const { return decode(outputs, data); }

Result<Event> Event::from_json(const nlohmann::json& entry) {
  if (!entry.is_object() || field_or<std::string>(entry, "type", "", &nlohmann::json::is_string) != "event" ||
      !entry.contains("name") || !entry["name"].is_string())
    return make_error("invalid_abi_type", "not an event ABI entry");
  const auto anonymous = field_or(entry, "anonymous", false, &nlohmann::json::is_boolean);
  if (!anonymous) return make_error("invalid_abi_type", "event `anonymous` must be true or false");
  auto types = params_from_json(entry, "inputs");
  if (!types) return types.error();
  Event ev{entry["name"].get<std::string>(), {}, *anonymous};
  for (std::size_t i = 0; i < types->size(); ++i) {
    const nlohmann::json& p = entry["inputs"][i];
    const auto indexed = field_or(p, "indexed", false, &nlohmann::json::is_boolean);
    const auto name = field_or<std::string>(p, "name", "", &nlohmann::json::is_string);
    if (!indexed || !name)
      return make_error("invalid_abi_type", "event input `indexed` must be a bool, `name` a string");
    ev.params.push_back({std::move((*types)[i]), *indexed, *name});
  }
  return ev;
}

std::string Event::signature() const {
  std::vector<AbiType> types;
  for (const auto& p : params) types.push_back(p.type);
  return name + "(" + join_canonical(types) + ")";
}

Bytes32 Event::topic0() const { return keccak256(std::string_view(signature())); }

Result<std::vector<AbiValue>> Event::decode(const std::vector<Bytes32>& topics, ByteView data) const {
  std::size_t indexed = std::count_if(params.begin(), params.end(), [](const EventParam& p) { return p.indexed; });
  std::size_t first = anonymous ? 0 : 1;
  if (topics.size() != indexed + first)
    return make_error("abi_event_mismatch", "log has " + std::to_string(topics.size()) + " topics, " + signature() +
                                                " needs " + std::to_string(indexed + first));
  if (!anonymous && topics[0] != topic0()) return make_error("abi_event_mismatch", "topic0 is not " + signature());
  std::vector<AbiType> data_types;
  for (const auto& p : params)
    if (!p.indexed) data_types.push_back(p.type);
  auto body = abi::decode(data_types, data);
  if (!body) return body.error();
  std::vector<AbiValue> out;
  std::size_t next_topic = first, next_data = 0;
  for (const auto& p : params) {
    if (!p.indexed) {
      out.push_back(std::move((*body)[next_data++]));
      continue;
    }
    const Bytes32& topic = topics[next_topic++];
    if (p.type.is_dynamic() || p.type.kind == AbiType::Kind::kArray || p.type.kind == AbiType::Kind::kTuple) {
      out.push_back(AbiValue::bytes(Bytes(topic.bytes.begin(), topic.bytes.end())));  // only the hash is logged
      continue;
    }
    auto v = abi::decode({p.type}, topic.view());
    if (!v) return v.error();
    out.push_back(std::move((*v)[0]));
  }
  return out;
}

}  // namespace han::abi
