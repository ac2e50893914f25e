// Lawson–Hanson NNLS: known solutions, KKT conditions on random problems, degenerate cases.
#include <gtest/gtest.h>

#include <random>

#include "nnls.h"

namespace han::validator {
namespace {

// KKT for min ½‖Ax − b‖², x ≥ 0: x ≥ 0, w = Aᵀ(b − Ax) ≤ 0 where x = 0, w = 0 where x > 0.
void expect_kkt(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x, double tol) {
  const Eigen::VectorXd w = A.transpose() * (b - A * x);
  const double scale = std::max(1.0, (A.transpose() * b).cwiseAbs().maxCoeff());
  for (int j = 0; j < x.size(); ++j) {
    EXPECT_GE(x[j], 0.0);
    if (x[j] > 0) {
      EXPECT_NEAR(w[j], 0.0, tol * scale) << "j=" << j;
    } else {
      EXPECT_LE(w[j], tol * scale) << "j=" << j;
    }
  }
}

TEST(Nnls, UnconstrainedOptimumInsideTheOrthant) {
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, 1;
  const Eigen::VectorXd want = Eigen::Vector2d(2, 3);
  NnlsStatus st;
  const Eigen::VectorXd x = nnls(A, A * want, &st);
  EXPECT_TRUE(st.converged);
  EXPECT_NEAR((x - want).norm(), 0, 1e-12);
  EXPECT_NEAR(st.residual_norm, 0, 1e-12);
}

TEST(Nnls, KnownActiveConstraint) {
  // min (x1 − 1)² + (x2 + 2)²: x = (1, 0), residual 2.
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd b = Eigen::Vector2d(1, -2);
  NnlsStatus st;
  const Eigen::VectorXd x = nnls(A, b, &st);
  EXPECT_NEAR(x[0], 1, 1e-12);
  EXPECT_EQ(x[1], 0);
  EXPECT_NEAR(st.residual_norm, 2, 1e-12);
}

TEST(Nnls, LawsonHansonTextbookExample) {
  // A classic small case (MATLAB lsqnonneg doc): C, d below; solution x = (0, 0.6929).
  Eigen::MatrixXd C(4, 2);
  C << 0.0372, 0.2869, 0.6861, 0.7071, 0.6233, 0.6245, 0.6344, 0.6170;
  Eigen::VectorXd d(4);
  d << 0.8587, 0.1781, 0.0747, 0.8405;
  const Eigen::VectorXd x = nnls(C, d);
  EXPECT_EQ(x[0], 0);
  EXPECT_NEAR(x[1], 0.6929, 1e-4);
  expect_kkt(C, d, x, 1e-10);
}

TEST(Nnls, RandomProblemsSatisfyKkt) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g;
  NnlsSolver solver;
  for (int trial = 0; trial < 300; ++trial) {
    const int m = 2 + static_cast<int>(rng() % 12), n = 1 + static_cast<int>(rng() % 40);
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) {
      b[i] = 10 * g(rng);
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    }
    Eigen::VectorXd x;
    const NnlsStatus st = solver.solve(A, b, x);
    EXPECT_TRUE(st.converged) << "trial " << trial;
    expect_kkt(A, b, x, 1e-8);
    EXPECT_NEAR(st.residual_norm, (A * x - b).norm(), 1e-9);
  }
}

TEST(Nnls, FrictionPyramidLikeProblemsMatchAnUnderdeterminedExactSolution) {
  // 6 rows, 32 columns, b inside the cone of the columns: the residual must reach 0.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  NnlsSolver solver;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd A(6, 32);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 32; ++j) A(i, j) = u(rng) - 0.3;
    Eigen::VectorXd c(32);
    for (int j = 0; j < 32; ++j) c[j] = u(rng) < 0.3 ? 5 * u(rng) : 0;
    Eigen::VectorXd x;
    const NnlsStatus st = solver.solve(A, A * c, x);
    EXPECT_TRUE(st.converged);
    EXPECT_LT(st.residual_norm, 1e-9 * (A * c).norm() + 1e-12);
  }
}

TEST(Nnls, DegenerateCases) {
  NnlsSolver s;
  Eigen::VectorXd x;
  // b = 0: x = 0.
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(4, 3);
  EXPECT_TRUE(s.solve(A, Eigen::VectorXd::Zero(4), x).converged);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(3));
  // All columns point away from b: x = 0, residual ‖b‖.
  Eigen::MatrixXd neg = -Eigen::MatrixXd::Identity(3, 3);
  NnlsStatus st = s.solve(neg, Eigen::Vector3d(1, 2, 2), x);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(3));
  EXPECT_NEAR(st.residual_norm, 3, 1e-12);
  // Zero matrix, duplicated and zero columns.
  EXPECT_TRUE(s.solve(Eigen::MatrixXd::Zero(3, 4), Eigen::Vector3d(1, 1, 1), x).converged);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(4));
  Eigen::MatrixXd dup(2, 3);
  dup << 1, 1, 0, 1, 1, 0;
  st = s.solve(dup, Eigen::Vector2d(2, 2), x);
  EXPECT_TRUE(st.converged);
  EXPECT_NEAR(x[0] + x[1], 2, 1e-12);
  EXPECT_NEAR(st.residual_norm, 0, 1e-12);
  // No variables at all.
  st = s.solve(Eigen::MatrixXd(3, 0), Eigen::Vector3d(1, 0, 0), x);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(x.size(), 0);
  EXPECT_NEAR(st.residual_norm, 1, 1e-15);
}

TEST(NnlsNormal, AgreesWithTheQrFormOnFullRankProblems) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  NnlsSolver a, b;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 20), m = n + static_cast<int>(rng() % 10);
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd y(m);
    for (int i = 0; i < m; ++i) {
      y[i] = 5 * g(rng);
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    }
    Eigen::VectorXd x1, x2;
    a.solve(A, y, x1);
    const NnlsStatus st = b.solve_normal(A.transpose() * A, A.transpose() * y, x2);
    EXPECT_TRUE(st.converged);
    EXPECT_LT((x1 - x2).norm(), 1e-8 * (1 + x1.norm())) << "trial " << trial;
    EXPECT_NEAR(st.objective, 0.5 * ((A * x2 - y).squaredNorm() - y.squaredNorm()), 1e-8 * (1 + y.squaredNorm()));
  }
}

TEST(NnlsNormal, RegularisedUnderdeterminedProblemsSatisfyKkt) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  NnlsSolver s;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 36);
    Eigen::MatrixXd A(6, n);
    Eigen::VectorXd y(6);
    for (int i = 0; i < 6; ++i) {
      y[i] = 100 * g(rng);
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    }
    Eigen::MatrixXd G = A.transpose() * A;
    G.diagonal().array() += 1e-6;
    const Eigen::VectorXd h = A.transpose() * y;
    Eigen::VectorXd x;
    EXPECT_TRUE(s.solve_normal(G, h, x).converged);
    const Eigen::VectorXd w = h - G * x;  // KKT of min ½xᵀGx − hᵀx, x ≥ 0
    for (int j = 0; j < n; ++j) {
      EXPECT_GE(x[j], 0);
      if (x[j] > 0) {
        EXPECT_NEAR(w[j], 0, 1e-7 * (1 + h.cwiseAbs().maxCoeff()));
      } else {
        EXPECT_LE(w[j], 1e-7 * (1 + h.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST(NnlsNormal, SingularGramLeavesDependentColumnsOut) {
  Eigen::MatrixXd A(2, 3);
  A << 1, 1, 0, 1, 1, 0;  // duplicated and zero columns: G singular
  NnlsSolver s;
  Eigen::VectorXd x;
  const NnlsStatus st = s.solve_normal(A.transpose() * A, A.transpose() * Eigen::Vector2d(2, 2), x);
  EXPECT_TRUE(st.converged);
  EXPECT_NEAR((A * x - Eigen::Vector2d(2, 2)).norm(), 0, 1e-12);
  EXPECT_EQ(x[2], 0);
  Eigen::VectorXd none;
  EXPECT_TRUE(s.solve_normal(Eigen::MatrixXd(0, 0), Eigen::VectorXd(0), none).converged);
}

TEST(Nnls, DeterministicAcrossSolverInstances) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 20);
  Eigen::VectorXd b = Eigen::VectorXd::Random(6);
  NnlsSolver s1, s2;
  Eigen::VectorXd x1, x2, x3;
  s1.solve(A, b, x1);
  s2.solve(Eigen::MatrixXd::Random(3, 5), Eigen::VectorXd::Random(3), x3);  // dirty workspace
  s2.solve(A, b, x2);
  EXPECT_EQ(x1, x2);
}

}  // namespace
}  // namespace han::validator
