#include "codec.h"

#include <nlohmann/json.hpp>

namespace han::registry {

uint256 u256_col(const sql::Stmt& st, int col) {
  auto v = parse_uint256_decimal(st.text(col));
  if (!v) throw sql::DbFailure{make_error("db_corrupt", "stored amount is not a uint256 decimal")};
  return *v;
}

Bytes encode_signatures(const std::vector<Signature>& sigs) {
  Bytes out;
  for (const auto& s : sigs) append(out, s.bytes);
  return out;
}

std::vector<Signature> signatures_col(const sql::Stmt& st, int col) {
  const Bytes b = st.blob(col);
  if (b.size() % 65 != 0) throw sql::DbFailure{make_error("db_corrupt", "stored signatures are not 65·k bytes")};
  std::vector<Signature> out(b.size() / 65);
  for (std::size_t i = 0; i < out.size(); ++i) std::copy_n(b.begin() + static_cast<std::ptrdiff_t>(65 * i), 65, out[i].bytes.begin());
  return out;
}

std::optional<uint256> checked_add(const uint256& a, const uint256& b) {
  if (b > std::numeric_limits<uint256>::max() - a) return std::nullopt;
  return a + b;
}

std::string json_strings(const std::vector<std::string>& items) { return nlohmann::json(items).dump(); }

}  // namespace han::registry
