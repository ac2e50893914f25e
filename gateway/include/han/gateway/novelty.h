// Novelty (SPEC §2 step 4, white paper Eq. 4–5): N = 1 − exp(−α·d_min), d_min the Euclidean distance to
// the nearest stored embedding of the same task, found with an approximate nearest-neighbour index
// (hnswlib's HNSW graph) so it stays fast at millions of episodes; N = 1 for an empty corpus.
#pragma once

#include <cstddef>
#include <map>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <span>
#include <string>
#include <vector>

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

/// One HNSW graph per task, and the embeddings of attempts still in progress. Thread-safe: concurrent
/// queries, one writer at a time per task.
class NoveltyIndex {
 public:
  /// An attempt's embedding held in the index while the attempt runs: every later `measure_and_hold` of its
  /// task measures against it until the Hold is destroyed (after `add` when the attempt is accepted, without
  /// it when the attempt is refused, so a refused episode leaves no trace in the corpus).
  class Hold {
   public:
    Hold() = default;
    Hold(Hold&& other) noexcept;
    Hold& operator=(Hold&& other) noexcept;
    ~Hold();

   private:
    friend class NoveltyIndex;
    Hold(NoveltyIndex* index, std::uint64_t id) : index_(index), id_(id) {}
    NoveltyIndex* index_ = nullptr;
    std::uint64_t id_ = 0;
  };
  struct Measured {
    std::optional<double> d_min;  ///< to the stored corpus and to the attempts in progress; nullopt: none
    Hold hold;                    ///< `v` itself, held for later measurements
  };

  explicit NoveltyIndex(NoveltyIndexParams params = {});
  ~NoveltyIndex();
  NoveltyIndex(const NoveltyIndex&) = delete;
  NoveltyIndex& operator=(const NoveltyIndex&) = delete;

  /// Approximate d_min to `task`'s corpus; nullopt when it is empty. A vector whose dimension differs from
  /// the task's corpus is `embedding_dimension` (field "embedding").
  Result<std::optional<double>> nearest_distance(const std::string& task, std::span<const float> v) const;
  /// d_min as `nearest_distance`, but also to the embeddings of attempts in progress, and `v` held, in one
  /// step: of two concurrent near-copies of one motion (different episodeHashes), the second is measured
  /// against the first, not against a corpus that holds neither yet.
  Result<Measured> measure_and_hold(const std::string& task, std::span<const float> v);
  /// Adds one embedding to `task`'s corpus (the first one fixes the task's dimension).
  Status add(const std::string& task, std::span<const float> v);
  std::size_t size(const std::string& task) const;

 private:
  struct Task;
  NoveltyIndexParams params_;
  mutable std::shared_mutex mu_;  // guards tasks_ (the map); each Task has its own lock
  std::map<std::string, std::unique_ptr<Task>> tasks_;
  struct Pending {
    std::string task;
    std::vector<float> v;
  };
  void release(std::uint64_t id);
  std::mutex pending_mu_;  // taken before mu_ (measure_and_hold); serialises measuring with holding
  std::map<std::uint64_t, Pending> pending_;
  std::uint64_t next_pending_ = 1;
};

}  // namespace han::gateway
