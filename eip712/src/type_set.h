// Internal: a validated `types` object of an eth_signTypedData_v4 document, and the EIP-712 encoding
// rules over it (encodeType, typeHash, hashStruct, encodeData).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "han/eip712/bytes.h"

namespace han::eip712::detail {

struct FieldDef {
  std::string name;
  std::string type;
};

/// `T[n]` / `T[]` split into element type and length (nullopt = dynamic); nullopt when not an array.
struct ArraySplit {
  std::string element;
  std::optional<std::size_t> length;
};
std::optional<ArraySplit> split_array(const std::string& type);

class TypeSet {
 public:
  /// Validates every struct: identifier names, unique fields, field types atomic or defined structs.
  static Result<TypeSet> parse(const nlohmann::json& types);

  bool has(const std::string& name) const { return structs_.count(name) != 0; }
  const std::vector<FieldDef>& fields(const std::string& name) const { return structs_.at(name); }
  std::vector<std::string> names() const;

  /// Structs reachable from `root` (including root itself).
  std::set<std::string> reachable(const std::string& root) const;
  /// encodeType(root): root's signature followed by its dependencies sorted by name.
  std::string encode_type(const std::string& root) const;
  Bytes32 type_hash(const std::string& name) const;

  /// hashStruct(name, value); `path` names value in errors.
  Result<Bytes32> hash_struct(const std::string& name, const nlohmann::json& value, const std::string& path,
                              int depth = 0) const;
  /// The 32-byte encodeData word of one value of `type`.
  Result<Bytes32> encode_value(const std::string& type, const nlohmann::json& value, const std::string& path,
                               int depth) const;

 private:
  std::map<std::string, std::vector<FieldDef>> structs_;
  std::map<std::string, std::map<std::string, std::size_t>> field_index_;  // struct → field name → position
  std::map<std::string, std::set<std::string>> deps_;  // struct → the struct types its fields use, once each
  mutable std::map<std::string, Bytes32> type_hashes_;  // memo: arrays of structs hash the same type often
};

}  // namespace han::eip712::detail
