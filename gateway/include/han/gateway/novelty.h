// Novelty (SPEC §2 step 4, white paper Eq. 4–5): N = 1 − exp(−α·d_min), d_min the Euclidean distance to
// the nearest stored embedding of the same task, found with an approximate nearest-neighbour index
// (hnswlib's HNSW graph) so it stays fast at millions of episodes; N = 1 for an empty corpus.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <span>
#include <string>

#include "han/eip712/result.h"

namespace han::gateway {

struct NoveltyIndexParams {
  unsigned m = 16;                ///< graph degree
  unsigned ef_construction = 200; ///< build beam
  unsigned ef_search = 64;        ///< query beam (≥ 1)
  std::size_t initial_capacity = 1024;  ///< per task; doubles when full
};

/// N from d_min (nullopt: empty corpus → 1).
double novelty_from_distance(std::optional<double> d_min, double alpha);

/// One HNSW graph per task. Thread-safe: concurrent queries, one writer at a time per task.
class NoveltyIndex {
 public:
  explicit NoveltyIndex(NoveltyIndexParams params = {});
  ~NoveltyIndex();
  NoveltyIndex(const NoveltyIndex&) = delete;
  NoveltyIndex& operator=(const NoveltyIndex&) = delete;

  /// Approximate d_min to `task`'s corpus; nullopt when it is empty. A vector whose dimension differs from
  /// the task's corpus is `embedding_dimension` (field "embedding").
  Result<std::optional<double>> nearest_distance(const std::string& task, std::span<const float> v) const;
  /// Adds one embedding to `task`'s corpus (the first one fixes the task's dimension).
  Status add(const std::string& task, std::span<const float> v);
  std::size_t size(const std::string& task) const;

 private:
  struct Task;
  NoveltyIndexParams params_;
  mutable std::shared_mutex mu_;  // guards tasks_ (the map); each Task has its own lock
  std::map<std::string, std::unique_ptr<Task>> tasks_;
};

}  // namespace han::gateway
