// Public log reads: entries, inclusion and consistency proofs (the documents of `hanctl log prove`).
#include "body.h"
#include "han/gateway/http/proof_json.h"
#include "han/registry/merkle.h"
#include "routes.h"

namespace han::gateway::http {

namespace {

constexpr std::uint64_t kMaxEntries = 1000;

Answer entries(const registry::Registry& reg, const Request& req) {
  auto start = u64_query(req, "start", 0);
  if (auto* a = refusal(start)) return *a;
  auto count = u64_query(req, "count", 100);
  if (auto* a = refusal(count)) return *a;
  if (std::get<std::uint64_t>(count) > kMaxEntries) {
    return error_answer(400, "invalid_field", "count must be at most " + std::to_string(kMaxEntries), "count");
  }
  auto size = reg.log_size();
  if (!size) return library_error(size.error());
  const std::uint64_t from = std::get<std::uint64_t>(start);
  if (from > *size) return error_answer(400, "index_out_of_range", "start is beyond the tree size", "start");
  auto digests = reg.log_entries(from, std::get<std::uint64_t>(count));
  if (!digests) return library_error(digests.error());
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < digests->size(); ++i) {
    const auto& d = (*digests)[i];
    list.push_back({{"index", from + i}, {"digest", d.hex()}, {"leafHash", registry::merkle::leaf_hash(d.bytes).hex()}});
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
  auto doc = inclusion_proof_json(reg, std::get<std::uint64_t>(index), size);
  if (!doc) return library_error(doc.error());
  return Answer{200, std::move(*doc), {}};
}

Answer consistency(const registry::Registry& reg, const Request& req) {
  auto from = u64_query(req, "from", std::nullopt);
  if (auto* a = refusal(from)) return *a;
  auto to = u64_query(req, "to", std::nullopt);
  if (auto* a = refusal(to)) return *a;
  auto doc = consistency_proof_json(reg, std::get<std::uint64_t>(from), std::get<std::uint64_t>(to));
  if (!doc) return library_error(doc.error());
  return Answer{200, std::move(*doc), {}};
}

}  // namespace

void add_log_routes(Router& router, const RouteContext& ctx) {
  const registry::Registry& reg = *ctx.deps.registry;
  router.add({"GET", "/v1/log/entries", {}, false, false, [&reg](const Request& r) { return entries(reg, r); }});
  router.add({"GET", "/v1/log/proof/inclusion", {}, false, false, [&reg](const Request& r) { return inclusion(reg, r); }});
  router.add({"GET", "/v1/log/proof/consistency", {}, false, false, [&reg](const Request& r) { return consistency(reg, r); }});
}

}  // namespace han::gateway::http
