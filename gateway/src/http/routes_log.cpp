// Public log reads: entries, inclusion and consistency proofs (the documents of `hanctl log prove`).
#include <variant>

#include "body.h"
#include "han/gateway/log_json.h"
#include "han/registry/merkle.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

constexpr std::uint64_t kMaxEntries = 1000;

struct Page {
  std::uint64_t start = 0, count = 0;
};

// ?start=&count= (count ≤ kMaxEntries), or the refusal.
std::variant<Page, Answer> page_query(const Request& req) {
  auto start = u64_query(req, "start", 0);
  if (auto* a = refusal(start)) return *a;
  auto count = u64_query(req, "count", 100);
  if (auto* a = refusal(count)) return *a;
  if (std::get<std::uint64_t>(count) > kMaxEntries) {
    return error_answer(400, "invalid_field", "count must be at most " + std::to_string(kMaxEntries), "count");
  }
  return Page{std::get<std::uint64_t>(start), std::get<std::uint64_t>(count)};
}

Answer entries(const registry::Registry& reg, const Request& req) {
  auto page = page_query(req);
  if (auto* a = std::get_if<Answer>(&page)) return *a;
  auto size = reg.log_size();
  if (!size) return library_error(size.error());
  const std::uint64_t from = std::get<Page>(page).start;
  if (from > *size) return error_answer(400, "index_out_of_range", "start is beyond the tree size", "start");
  auto digests = reg.log_entries(from, std::get<Page>(page).count);
  if (!digests) return library_error(digests.error());
  // ?attestations=true: each entry with the stored attestation it stands for (what an auditor recomputes).
  const auto with = req.query.find("attestations");
  const bool with_attestations = with != req.query.end() && (with->second == "true" || with->second == "1");
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < digests->size(); ++i) {
    const auto& d = (*digests)[i];
    nlohmann::json entry = {{"index", from + i}, {"digest", d.hex()}, {"leafHash", registry::merkle::leaf_hash(d.bytes).hex()}};
    if (with_attestations) {
      auto stored = reg.attestation_at(from + i);
      if (!stored) return library_error(stored.error());
      entry["attestation"] = *stored ? attestation_entry_json(**stored, reg.config().domain) : nlohmann::json(nullptr);
    }
    list.push_back(std::move(entry));
  }
  return Answer{200, {{"treeSize", *size}, {"start", from}, {"entries", std::move(list)}}, {}};
}

Answer inclusion(const registry::Registry& reg, const Request& req) {
  auto index = u64_query(req, "index", std::nullopt);
  if (auto* a = refusal(index)) return *a;
  std::optional<std::uint64_t> size;
  if (req.query.count("size")) {
    auto s = u64_query(req, "size", std::nullopt);
    if (auto* a = refusal(s)) return *a;
    size = std::get<std::uint64_t>(s);
  }
  auto proof = reg.inclusion_proof(std::get<std::uint64_t>(index), size);
  if (!proof) return library_error(proof.error());
  auto root = reg.log_root(proof->tree_size);
  if (!root) return library_error(root.error());
  return Answer{200, inclusion_proof_json(*proof, *root), {}};
}

Answer consistency(const registry::Registry& reg, const Request& req) {
  auto from = u64_query(req, "from", std::nullopt);
  if (auto* a = refusal(from)) return *a;
  auto to = u64_query(req, "to", std::nullopt);
  if (auto* a = refusal(to)) return *a;
  const std::uint64_t m = std::get<std::uint64_t>(from), n = std::get<std::uint64_t>(to);
  auto proof = reg.consistency_proof(m, n);
  if (!proof) return library_error(proof.error(), {{"size", "to"}});  // the registry checks `to` as a tree size
  auto root1 = reg.log_root(m);
  if (!root1) return library_error(root1.error());
  auto root2 = reg.log_root(n);
  if (!root2) return library_error(root2.error());
  return Answer{200, consistency_proof_json(m, n, *root1, *root2, *proof), {}};
}

// Every signed checkpoint, oldest first, a page at a time (the auditor checks each and the proofs between).
Answer checkpoints(const registry::Registry& reg, const Request& req) {
  auto page = page_query(req);
  if (auto* a = std::get_if<Answer>(&page)) return *a;
  const auto [from, count] = std::get<Page>(page);
  auto got = reg.checkpoints(from, count);
  if (!got) return library_error(got.error());
  nlohmann::json list = nlohmann::json::array();
  for (const auto& cp : got->checkpoints) list.push_back(checkpoint_json(cp, reg.config().domain));
  return Answer{200, {{"total", got->total}, {"start", from}, {"checkpoints", std::move(list)}}, {}};
}

}  // namespace

void add_log_routes(Router& router, const RouteContext& ctx) {
  const registry::Registry& reg = *ctx.deps.registry;
  router.add({"GET", "/v1/log/entries", {}, false, false, [&reg](const Request& r) { return entries(reg, r); }});
  router.add({"GET", "/v1/log/checkpoints", {}, false, false, [&reg](const Request& r) { return checkpoints(reg, r); }});
  router.add({"GET", "/v1/log/proof/inclusion", {}, false, false, [&reg](const Request& r) { return inclusion(reg, r); }});
  router.add({"GET", "/v1/log/proof/consistency", {}, false, false, [&reg](const Request& r) { return consistency(reg, r); }});
}

}  // namespace han::gateway::http
