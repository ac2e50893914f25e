// bench_novelty [N] [DIM]: the novelty index (hnswlib HNSW) at N stored embeddings of one task: inserts/s,
// queries/s and recall@1, beside exact brute force on the same corpus (the baseline it replaces).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "han/gateway/novelty.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double brute_force(const std::vector<float>& corpus, std::size_t dim, const float* q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + dim <= corpus.size(); i += dim) {
    double s = 0;
    for (std::size_t k = 0; k < dim; ++k) s += (double(corpus[i + k]) - q[k]) * (double(corpus[i + k]) - q[k]);
    best = std::min(best, s);
  }
  return std::sqrt(best);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 200000;
  const std::size_t dim = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 64;
  constexpr std::size_t kQueries = 200;
  std::mt19937 rng(1);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<float> corpus(n * dim), queries(kQueries * dim);
  for (auto& x : corpus) x = g(rng);
  for (auto& x : queries) x = g(rng);

  han::gateway::NoveltyIndex index;
  auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    if (!index.add("task", {corpus.data() + i * dim, dim})) return 1;
    if ((i + 1) % 50000 == 0) std::printf("  %zu inserted (%.0f/s)\n", i + 1, double(i + 1) / seconds_since(t0));
  }
  const double insert_s = seconds_since(t0);

  std::vector<double> approx(kQueries);
  t0 = std::chrono::steady_clock::now();
  for (std::size_t q = 0; q < kQueries; ++q) approx[q] = index.nearest_distance("task", {queries.data() + q * dim, dim}).value().value();
  const double ann_s = seconds_since(t0);

  std::size_t exact = 0;
  t0 = std::chrono::steady_clock::now();
  for (std::size_t q = 0; q < kQueries; ++q) {
    if (approx[q] <= brute_force(corpus, dim, queries.data() + q * dim) * (1 + 1e-5)) ++exact;
  }
  const double brute_s = seconds_since(t0);
  std::printf("N = %zu, dim = %zu: insert %.0f/s; HNSW query %.1f µs (%.0f/s), recall@1 %zu/%zu; brute force %.1f ms "
              "per query (%.0f×)\n",
              n, dim, double(n) / insert_s, 1e6 * ann_s / kQueries, kQueries / ann_s, exact, kQueries,
              1e3 * brute_s / kQueries, brute_s / ann_s);
  return 0;
}
