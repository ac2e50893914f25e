#include "han/eip712/typed_data.h"

#include <array>

#include "han/eip712/hash.h"
#include "type_set.h"

namespace han::eip712 {
namespace {

using detail::TypeSet;
using nlohmann::json;

// The EIP712Domain fields ethers knows, in the only order ethers will hash them. Documents must use a subset
// in this order with these types, so that ethers, eth-sig-util and viem all hash the same domain.
constexpr std::array<std::pair<const char*, const char*>, 5> kDomainFields = {{{"name", "string"},
                                                                               {"version", "string"},
                                                                               {"chainId", "uint256"},
                                                                               {"verifyingContract", "address"},
                                                                               {"salt", "bytes32"}}};

const char* canonical_domain_type(const std::string& name) {
  for (const auto& [n, t] : kDomainFields)
    if (name == n) return t;
  return nullptr;
}

// Checks the declared EIP712Domain, or derives it from the domain's keys as ethers and viem do.
Result<json> domain_type(const json& types, const json& domain) {
  if (!domain.is_object()) return make_error("invalid_typed_data", "domain must be an object", "domain");
  for (const auto& [key, _] : domain.items())
    if (!canonical_domain_type(key)) return make_error("unknown_field", "not an EIP712Domain field", "domain." + key);
  if (!types.contains("EIP712Domain")) {
    json derived = json::array();
    for (const auto& [n, t] : kDomainFields)
      if (domain.contains(n)) derived.push_back({{"name", n}, {"type", t}});
    return derived;
  }
  const json& declared = types["EIP712Domain"];
  if (!declared.is_array()) return make_error("invalid_type", "EIP712Domain must be an array", "types.EIP712Domain");
  std::size_t next = 0;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    const json& f = declared[i];
    const std::string at = "types.EIP712Domain[" + std::to_string(i) + "]";
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string() || !f.contains("type"))
      return make_error("invalid_type", "a field must be {name, type}", at);
    while (next < kDomainFields.size() && f["name"] != kDomainFields[next].first) ++next;
    if (next == kDomainFields.size() || f["type"] != kDomainFields[next].second)
      return make_error("invalid_type",
                        "EIP712Domain fields must be a subset of name, version, chainId, verifyingContract, salt in "
                        "that order with their standard types",
                        at);
    ++next;
  }
  return declared;
}

Status check_document_shape(const json& doc) {
  if (!doc.is_object()) return make_error("invalid_typed_data", "typed data must be a JSON object", "");
  for (const char* key : {"types", "primaryType", "domain", "message"})
    if (!doc.contains(key)) return make_error("invalid_typed_data", "missing top-level key", key);
  for (const auto& [key, _] : doc.items())
    if (key != "types" && key != "primaryType" && key != "domain" && key != "message")
      return make_error("unknown_field", "unknown top-level key", key);
  if (!doc["primaryType"].is_string())
    return make_error("invalid_typed_data", "primaryType must be a string", "primaryType");
  return ok_status();
}

// Every declared struct must be used by the primary type (EIP712Domain aside): ethers refuses otherwise.
Status check_all_used(const TypeSet& set, const std::string& primary) {
  auto used = set.reachable(primary);
  for (const auto& name : set.names())
    if (name != "EIP712Domain" && !used.count(name))
      return make_error("unused_type", "type is not used by primaryType " + primary, "types." + name);
  return ok_status();
}

}  // namespace

Result<TypedDataHashes> hash_typed_data(const json& document) {
  if (auto st = check_document_shape(document); !st) return st.error();
  const std::string primary = document["primaryType"].get<std::string>();
  auto domain_fields = domain_type(document["types"], document["domain"]);
  if (!domain_fields) return domain_fields.error();
  json types = document["types"];
  if (types.is_object()) types["EIP712Domain"] = *domain_fields;
  auto set = TypeSet::parse(types);
  if (!set) return set.error();
  if (primary == "EIP712Domain")
    return make_error("invalid_typed_data", "primaryType cannot be EIP712Domain", "primaryType");
  if (!set->has(primary)) return make_error("unknown_type", "primaryType is not defined in types", "primaryType");
  if (auto st = check_all_used(*set, primary); !st) return st.error();

  TypedDataHashes out;
  auto domain_hash = set->hash_struct("EIP712Domain", document["domain"], "domain");
  if (!domain_hash) return domain_hash.error();
  auto struct_hash = set->hash_struct(primary, document["message"], "message");
  if (!struct_hash) return struct_hash.error();
  out.domain_separator = *domain_hash;
  out.struct_hash = *struct_hash;
  out.digest = eip712_digest(out.domain_separator, out.struct_hash);
  return out;
}

Bytes32 eip712_digest(const Bytes32& domain_separator, const Bytes32& struct_hash) {
  std::array<std::uint8_t, 66> buf{};
  buf[0] = 0x19;
  buf[1] = 0x01;
  std::copy(domain_separator.bytes.begin(), domain_separator.bytes.end(), buf.begin() + 2);
  std::copy(struct_hash.bytes.begin(), struct_hash.bytes.end(), buf.begin() + 34);
  return keccak256(buf);
}

Result<std::string> encode_type(const json& types, const std::string& primary_type) {
  auto set = TypeSet::parse(types);
  if (!set) return set.error();
  if (!set->has(primary_type)) return make_error("unknown_type", "type is not defined", "types." + primary_type);
  return set->encode_type(primary_type);
}

Result<Bytes32> hash_struct(const json& types, const std::string& type, const json& value, const std::string& path) {
  auto set = TypeSet::parse(types);
  if (!set) return set.error();
  if (!set->has(type)) return make_error("unknown_type", "type is not defined", "types." + type);
  return set->hash_struct(type, value, path);
}

}  // namespace han::eip712
