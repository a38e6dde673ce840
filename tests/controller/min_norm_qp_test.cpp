// MinNormQp for a one-dimensional null space (n = 7), its closed form, against the general
// Goldfarb-Idnani path of the same class on the two-column basis [N, 0] (the same problem, a
// different algorithm), and the near-zero and non-finite rows the closed form must handle.
#include "min_norm_qp.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

namespace aerowrench::controller {
namespace {

constexpr double kTol = 1e-9;

NullBasis column(const Eigen::VectorXd& n) { return n.normalized(); }

NullBasis with_zero_column(const NullBasis& N) {
  NullBasis N2 = NullBasis::Zero(N.rows(), 2);
  N2.col(0) = N.col(0);
  return N2;
}

TEST(MinNormQp, OneDimensionalClosedFormMatchesTheGeneralSolver) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> width(0.0, 1.0);
  int feasible = 0, infeasible = 0, mixed_signs = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd n(7), c(7), w(7);
    for (int i = 0; i < 7; ++i) {
      n[i] = normal(rng);
      c[i] = normal(rng);
      w[i] = 2.0 * width(rng);
    }
    if (trial % 5 == 0) n[trial % 7] = 0.0;  // a rotor the null vector does not move
    const NullBasis N = column(n);
    mixed_signs += (N.col(0).maxCoeff() > 0.0 && N.col(0).minCoeff() < 0.0) ? 1 : 0;
    const RotorVector lo = c - w, hi = c + w;
    MinNormQp one(N), two(with_zero_column(N));
    MinNormQp::Vector z1, z2;
    const bool ok1 = one.solve(lo, hi, kTol, z1), ok2 = two.solve(lo, hi, kTol, z2);
    ASSERT_EQ(ok1, ok2) << "trial " << trial;
    if (!ok1) {
      ++infeasible;
      continue;
    }
    ++feasible;
    ASSERT_EQ(z1.size(), 1);
    EXPECT_NEAR(z1[0], z2[0], 1e-9) << "trial " << trial;
    EXPECT_NEAR(z2[1], 0.0, 1e-12);
    const Eigen::VectorXd u = N * z1;
    EXPECT_TRUE(((u - lo).array() >= -kTol).all() && ((hi - u).array() >= -kTol).all());
  }
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(mixed_signs, 1000);
}

TEST(MinNormQp, ANearZeroEntryDoesNotMakeAFeasibleProblemInfeasible) {
  Eigen::VectorXd n(7);
  n << 1e-17, 0.4, -0.4, 0.4, -0.4, 0.4, -0.4;
  const NullBasis N = n;  // 1e-17 is below any rounding of the normalisation
  RotorVector lo = RotorVector::Constant(7, -1.0), hi = RotorVector::Constant(7, 1.0);
  lo[0] = 1e-12;  // violated at z = 0 by far less than the tolerance
  MinNormQp qp(N);
  MinNormQp::Vector z;
  ASSERT_TRUE(qp.solve(lo, hi, kTol, z));
  EXPECT_EQ(z[0], 0.0);
  lo[0] = 1e-6;  // violated by more than the tolerance, and no z can fix it
  EXPECT_FALSE(qp.solve(lo, hi, kTol, z));
}

TEST(MinNormQp, NonFiniteBoundsAreInfeasibleNotIgnored) {
  Eigen::VectorXd n(7);
  n << 0.3, -0.4, 0.4, -0.4, 0.4, -0.4, 0.3;
  MinNormQp qp(column(n));
  RotorVector lo = RotorVector::Constant(7, -1.0), hi = RotorVector::Constant(7, 1.0);
  lo[3] = std::numeric_limits<double>::quiet_NaN();
  MinNormQp::Vector z;
  EXPECT_FALSE(qp.solve(lo, hi, kTol, z));
}

}  // namespace
}  // namespace aerowrench::controller
