#include "han/gateway/http/proof_json.h"

namespace han::gateway {

namespace {
nlohmann::json hashes(const std::vector<Bytes32>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& h : v) out.push_back(h.hex());
  return out;
}
}  // namespace

Result<nlohmann::json> inclusion_proof_json(const registry::Registry& reg, std::uint64_t index,
                                            std::optional<std::uint64_t> size) {
  auto p = reg.inclusion_proof(index, size);
  if (!p) return p.error();
  auto root = reg.log_root(p->tree_size);
  if (!root) return root.error();
  return nlohmann::json{{"type", "inclusion"}, {"leaf_index", p->index}, {"tree_size", p->tree_size},
                        {"leaf_hash", p->leaf_hash.hex()}, {"root", root->hex()}, {"proof", hashes(p->proof)}};
}

Result<nlohmann::json> consistency_proof_json(const registry::Registry& reg, std::uint64_t from, std::uint64_t to) {
  auto proof = reg.consistency_proof(from, to);
  if (!proof) return proof.error();
  auto root1 = reg.log_root(from);
  if (!root1) return root1.error();
  auto root2 = reg.log_root(to);
  if (!root2) return root2.error();
  return nlohmann::json{{"type", "consistency"}, {"size1", from}, {"size2", to}, {"root1", root1->hex()},
                        {"root2", root2->hex()}, {"proof", hashes(*proof)}};
}

}  // namespace han::gateway
