// Novelty (SPEC §2 step 4): the HNSW index against exact brute force on random embeddings, N for an empty
// corpus, one dimension per task; the corpus persisted in the registry.
#include <random>

#include <gtest/gtest.h>

#include "han/gateway/novelty.h"

using namespace han;
using namespace han::gateway;

namespace {

std::vector<std::vector<float>> random_vectors(std::size_t n, std::size_t dim, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<std::vector<float>> out(n, std::vector<float>(dim));
  for (auto& v : out) {
    for (auto& x : v) x = g(rng);
  }
  return out;
}

// The test oracle: exact d_min by brute force, in double precision.
double brute_force_d_min(const std::vector<std::vector<float>>& corpus, const std::vector<float>& q) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& v : corpus) {
    double s = 0;
    for (std::size_t i = 0; i < q.size(); ++i) s += (double(v[i]) - q[i]) * (double(v[i]) - q[i]);
    best = std::min(best, std::sqrt(s));
  }
  return best;
}

TEST(Novelty, EmptyCorpusIsFullyNovel) {
  NoveltyIndex index;
  const std::vector<float> q{1, 2, 3};
  EXPECT_FALSE(index.nearest_distance("walk", q).value().has_value());
  EXPECT_EQ(novelty_from_distance(std::nullopt, 1.0), 1.0);
  EXPECT_EQ(novelty_from_distance(0.0, 1.0), 0.0);
  EXPECT_NEAR(novelty_from_distance(2.0, 0.5), 1.0 - std::exp(-1.0), 1e-15);
}

TEST(Novelty, ApproximateIndexAgreesWithBruteForce) {
  constexpr std::size_t kCorpus = 5000, kDim = 32, kQueries = 300;
  const auto corpus = random_vectors(kCorpus, kDim, 7);
  const auto queries = random_vectors(kQueries, kDim, 8);
  NoveltyIndexParams params;
  params.initial_capacity = 64;  // grows by resizing along the way
  NoveltyIndex index(params);
  for (const auto& v : corpus) ASSERT_TRUE(index.add("walk", v).ok());
  EXPECT_EQ(index.size("walk"), kCorpus);
  std::size_t exact = 0;
  double worst_novelty_gap = 0;
  for (const auto& q : queries) {
    const double truth = brute_force_d_min(corpus, q);
    const double approx = index.nearest_distance("walk", q).value().value();
    EXPECT_GE(approx, truth * (1 - 1e-5));  // never nearer than the true nearest
    if (approx <= truth * (1 + 1e-5)) ++exact;
    worst_novelty_gap = std::max(worst_novelty_gap, novelty_from_distance(approx, 0.2) - novelty_from_distance(truth, 0.2));
  }
  EXPECT_GE(exact, kQueries * 95 / 100) << "recall@1 " << exact << "/" << kQueries;
  EXPECT_LT(worst_novelty_gap, 0.05);
  // A stored vector is found at distance 0.
  EXPECT_NEAR(index.nearest_distance("walk", corpus[123]).value().value(), 0.0, 1e-6);
}

TEST(Novelty, OneDimensionAndOneCorpusPerTask) {
  NoveltyIndex index;
  ASSERT_TRUE(index.add("walk", std::vector<float>{0, 0}).ok());
  const auto wrong = index.nearest_distance("walk", std::vector<float>{0, 0, 0});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, "embedding_dimension");
  EXPECT_EQ(wrong.error().field, "embedding");
  EXPECT_EQ(index.add("walk", std::vector<float>{1}).error().code, "embedding_dimension");
  // Another task has its own corpus (and dimension).
  EXPECT_FALSE(index.nearest_distance("run", std::vector<float>{5, 5, 5}).value().has_value());
  ASSERT_TRUE(index.add("run", std::vector<float>{3, 4, 0}).ok());
  EXPECT_NEAR(index.nearest_distance("run", std::vector<float>{0, 0, 0}).value().value(), 5.0, 1e-6);
  EXPECT_NEAR(index.nearest_distance("walk", std::vector<float>{3, 4}).value().value(), 5.0, 1e-6);
}

// An attempt in progress counts for every later measurement of its task until its Hold ends; an
// embedding of another dimension or task is not compared.
TEST(Novelty, AnAttemptInProgressCountsUntilItsHoldEnds) {
  NoveltyIndex index;
  ASSERT_TRUE(index.add("walk", std::vector<float>{30, 40}).ok());
  auto a = index.measure_and_hold("walk", std::vector<float>{0, 0}).value();
  EXPECT_NEAR(a.d_min.value(), 50.0, 1e-4);
  auto b = index.measure_and_hold("walk", std::vector<float>{3, 4}).value();
  EXPECT_NEAR(b.d_min.value(), 5.0, 1e-9);  // a, in progress
  EXPECT_FALSE(index.measure_and_hold("run", std::vector<float>{0, 0}).value().d_min.has_value());
  EXPECT_FALSE(index.measure_and_hold("jump", std::vector<float>{0, 0, 0}).value().d_min.has_value());
  EXPECT_EQ(index.size("walk"), 1u);  // holding stores nothing
  a.hold = NoveltyIndex::Hold();      // a ends (refused): b is still held
  EXPECT_NEAR(index.measure_and_hold("walk", std::vector<float>{0, 0}).value().d_min.value(), 5.0, 1e-9);
  { auto gone = std::move(b); }
  EXPECT_NEAR(index.measure_and_hold("walk", std::vector<float>{0, 0}).value().d_min.value(), 50.0, 1e-4);
}

}  // namespace
