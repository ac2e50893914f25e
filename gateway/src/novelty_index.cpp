#include <hnswlib/hnswlib.h>

#include <cmath>
#include <mutex>

#include "han/gateway/novelty.h"

namespace han::gateway {

double novelty_from_distance(std::optional<double> d_min, double alpha) {
  if (!d_min) return 1.0;
  return 1.0 - std::exp(-alpha * *d_min);
}

struct NoveltyIndex::Task {
  std::size_t dim = 0;
  std::unique_ptr<hnswlib::L2Space> space;
  std::unique_ptr<hnswlib::HierarchicalNSW<float>> graph;
  std::size_t count = 0;
  mutable std::shared_mutex mu;
};

NoveltyIndex::NoveltyIndex(NoveltyIndexParams params) : params_(params) {}
NoveltyIndex::~NoveltyIndex() = default;

namespace {
Error wrong_dimension(std::size_t want, std::size_t got) {
  return make_error("embedding_dimension",
                    "this task's embeddings have " + std::to_string(want) + " dimensions, not " + std::to_string(got),
                    "embedding");
}
}  // namespace

Result<std::optional<double>> NoveltyIndex::nearest_distance(const std::string& task, std::span<const float> v) const {
  std::shared_lock map_lock(mu_);
  auto it = tasks_.find(task);
  if (it == tasks_.end()) return std::optional<double>();
  const Task& t = *it->second;
  std::shared_lock lock(t.mu);
  if (t.count == 0) return std::optional<double>();
  if (v.size() != t.dim) return wrong_dimension(t.dim, v.size());
  try {
    auto result = t.graph->searchKnn(v.data(), 1);
    if (result.empty()) return std::optional<double>();
    return std::optional<double>(std::sqrt(static_cast<double>(result.top().first)));  // L2Space is squared
  } catch (const std::exception& e) {
    return make_error("novelty_index_error", e.what());
  }
}

Status NoveltyIndex::add(const std::string& task, std::span<const float> v) {
  if (v.empty()) return make_error("embedding_dimension", "an embedding needs at least one value", "embedding");
  Task* t = nullptr;
  {
    std::unique_lock map_lock(mu_);
    auto& slot = tasks_[task];
    if (!slot) {
      slot = std::make_unique<Task>();
      slot->dim = v.size();
      slot->space = std::make_unique<hnswlib::L2Space>(v.size());
      slot->graph = std::make_unique<hnswlib::HierarchicalNSW<float>>(slot->space.get(), params_.initial_capacity,
                                                                       params_.m, params_.ef_construction);
      slot->graph->setEf(params_.ef_search);
    }
    t = slot.get();
  }
  std::unique_lock lock(t->mu);
  if (v.size() != t->dim) return wrong_dimension(t->dim, v.size());
  try {
    if (t->count == t->graph->max_elements_) t->graph->resizeIndex(2 * t->count);
    t->graph->addPoint(v.data(), t->count);
    ++t->count;
  } catch (const std::exception& e) {
    return make_error("novelty_index_error", e.what());
  }
  return ok_status();
}

namespace {
double euclidean(std::span<const float> a, std::span<const float> b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(s);
}
}  // namespace

Result<NoveltyIndex::Measured> NoveltyIndex::measure_and_hold(const std::string& task, std::span<const float> v) {
  std::lock_guard lock(pending_mu_);
  auto stored = nearest_distance(task, v);
  if (!stored) return stored.error();
  std::optional<double> d = *stored;
  // As many as attempts run at once (the bounded work queue): a scan, exact.
  for (const auto& [id, p] : pending_) {
    if (p.task != task || p.v.size() != v.size()) continue;  // another dimension fails at `add`, not here
    const double e = euclidean(p.v, v);
    if (!d || e < *d) d = e;
  }
  const std::uint64_t id = next_pending_++;
  pending_.emplace(id, Pending{task, std::vector<float>(v.begin(), v.end())});
  return Measured{d, Hold(this, id)};
}

void NoveltyIndex::release(std::uint64_t id) {
  std::lock_guard lock(pending_mu_);
  pending_.erase(id);
}

NoveltyIndex::Hold::Hold(Hold&& other) noexcept : index_(other.index_), id_(other.id_) { other.index_ = nullptr; }

NoveltyIndex::Hold& NoveltyIndex::Hold::operator=(Hold&& other) noexcept {
  if (this != &other) {
    if (index_) index_->release(id_);
    index_ = other.index_;
    id_ = other.id_;
    other.index_ = nullptr;
  }
  return *this;
}

NoveltyIndex::Hold::~Hold() {
  if (index_) index_->release(id_);
}

std::size_t NoveltyIndex::size(const std::string& task) const {
  std::shared_lock map_lock(mu_);
  auto it = tasks_.find(task);
  if (it == tasks_.end()) return 0;
  std::shared_lock lock(it->second->mu);
  return it->second->count;
}

}  // namespace han::gateway
