#include "aerowrench/design/allocation_matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <random>

namespace aerowrench {
namespace {

TEST(AllocationMatrix, ColumnMatchesHandDerivation) {
  Rotor r;
  r.position_B_m = {1.0, 0.0, 0.0};
  r.direction_B = {0.0, 0.0, 1.0};
  r.spin = -1;
  r.drag_ratio_m = 0.1;
  // r x v = (1,0,0) x (0,0,1) = (0,-1,0); sigma k v = (0,0,-0.1).
  Wrench expected;
  expected << 0, 0, 1, 0, -1, -0.1;
  EXPECT_NEAR((allocation_column(r) - expected).norm(), 0.0, 1e-15);

  r.position_B_m = {0.0, 2.0, 0.0};
  r.direction_B = {1.0, 0.0, 0.0};
  r.spin = 1;
  // (0,2,0) x (1,0,0) = (0,0,-2); + 0.1 (1,0,0).
  expected << 1, 0, 0, 0.1, 0, -2;
  EXPECT_NEAR((allocation_column(r) - expected).norm(), 0.0, 1e-15);
}

TEST(AllocationMatrix, MatrixStacksColumnsInRotorOrder) {
  Design d;
  for (int i = 0; i < 3; ++i) {
    Rotor r;
    r.position_B_m = {0.1 * i, 0.2, -0.3};
    r.direction_B = Eigen::Vector3d(1.0, i, 2.0).normalized();
    r.spin = i % 2 ? 1 : -1;
    r.drag_ratio_m = 0.02;
    d.rotors.push_back(r);
  }
  const AllocationMatrix F = allocation_matrix(d);
  ASSERT_EQ(F.cols(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(Wrench(F.col(i)), allocation_column(d.rotors[i]));
}

TEST(AllocationMatrix, RankConditionAndNullSpaceOfKnownMatrix) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(6, 8);
  for (int i = 0; i < 6; ++i) F(i, i) = i + 1.0;  // singular values 6..1
  F(0, 6) = 1.0;                                  // column 7 duplicates a multiple of column 1
  EXPECT_EQ(matrix_rank(F), 6);
  EXPECT_NEAR(condition_number(F.leftCols(6)), 6.0, 1e-12);
  const Eigen::MatrixXd N = null_space(F);
  ASSERT_EQ(N.cols(), 2);
  EXPECT_NEAR((F * N).norm(), 0.0, 1e-12);
  EXPECT_NEAR((N.transpose() * N - Eigen::MatrixXd::Identity(2, 2)).norm(), 0.0, 1e-12);
  // null(F) = span(e_8, e_7 - e_1): the projector onto it is known in closed form.
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(8, 2);
  basis(7, 0) = 1.0;
  basis(6, 1) = 1.0 / std::sqrt(2.0);
  basis(0, 1) = -1.0 / std::sqrt(2.0);
  EXPECT_NEAR((N * N.transpose() - basis * basis.transpose()).norm(), 0.0, 1e-12);

  Eigen::MatrixXd deficient = F;
  deficient.row(5).setZero();
  EXPECT_EQ(matrix_rank(deficient), 5);
  EXPECT_TRUE(std::isinf(condition_number(deficient)));
  EXPECT_TRUE(std::isinf(condition_number(Eigen::MatrixXd::Identity(6, 5))));
}

// A flat hexarotor (v_i = e_3 at r_i = 0.4 R_z(pi (2i - 1) / 6) e_1, alternating spins) spans
// only f_z and the three torques. Its non-zero rows are orthogonal, so the singular values are their
// norms: sqrt(6) (f_z), 0.4 sqrt(3) twice (tau_x, tau_y), k sqrt(6) (tau_z); rank 4, whatever
// rounding leaves in sigma_5 and sigma_6.
TEST(AllocationMatrix, FlatHexarotorHasRankFourAndInfiniteCondition) {
  Design d;
  for (int i = 1; i <= 6; ++i) {
    Rotor r;
    const double psi = M_PI * (2 * i - 1) / 6.0;
    r.position_B_m = {0.4 * std::cos(psi), 0.4 * std::sin(psi), 0.0};
    r.spin = i % 2 == 0 ? 1 : -1;
    r.drag_ratio_m = 0.01574;
    d.rotors.push_back(r);
  }
  const Eigen::MatrixXd F = allocation_matrix(d);
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(F).singularValues();
  EXPECT_NEAR(s(0), std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(s(1), 0.4 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s(2), 0.4 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s(3), 0.01574 * std::sqrt(6.0), 1e-12);
  EXPECT_LT(s(4), 1e-12 * s(0));
  EXPECT_EQ(matrix_rank(F), 4);
  EXPECT_TRUE(std::isinf(condition_number(F)));
}

TEST(AllocationMatrix, ConditionNumberAgreesWithSvdOnRandomMatrices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd F(6, 7 + trial % 5);
    for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = normal(rng);
    // Independent: cond = sqrt(lambda_max / lambda_min) of F F^T.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F * F.transpose());
    const double expected = std::sqrt(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
    EXPECT_NEAR(condition_number(F), expected, 1e-9 * expected);
  }
}

TEST(AllocationMatrix, BalancedMeansColumnsSumToZero) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(6, 2);
  F.col(0) << 1, 2, 3, 4, 5, 6;
  F.col(1) = -F.col(0);
  EXPECT_TRUE(is_balanced(F));
  F(0, 1) += 1e-6;
  EXPECT_FALSE(is_balanced(F));
  EXPECT_TRUE(is_balanced(F, 1e-5));
}

// A design with a strictly positive null vector by construction: 6 random columns and a 7th
// equal to minus their positive combination with weights w.
Eigen::MatrixXd omniplus_by_construction(const Eigen::VectorXd& weights, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd F(6, 7);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) F(i, j) = normal(rng);
  F.col(6) = -F.leftCols(6) * weights;
  return F;
}

TEST(Omniplus, PositiveNullVectorIsFoundAndMatchesConstruction) {
  std::mt19937 rng(11);
  Eigen::VectorXd weights(6);
  weights << 0.5, 1.0, 2.0, 0.7, 1.5, 0.9;
  const Eigen::MatrixXd F = omniplus_by_construction(weights, rng);
  const OmniplusReport report = check_omniplus(F);
  EXPECT_TRUE(report.omniplus) << report.reason;
  EXPECT_EQ(report.rank, 6);
  ASSERT_EQ(report.null_vector.size(), 7);
  EXPECT_NEAR((F * report.null_vector).norm(), 0.0, 1e-9);
  // null(F) is one-dimensional: b is [w; 1] up to scale, max-normalised.
  Eigen::VectorXd expected(7);
  expected << weights, 1.0;
  expected /= expected.maxCoeff();
  EXPECT_NEAR((report.null_vector - expected).norm(), 0.0, 1e-9);
}

TEST(Omniplus, MixedSignNullVectorIsNotOmniplus) {
  std::mt19937 rng(12);
  Eigen::VectorXd weights(6);
  weights << 0.5, -1.0, 2.0, 0.7, 1.5, 0.9;
  const OmniplusReport report = check_omniplus(omniplus_by_construction(weights, rng));
  EXPECT_FALSE(report.omniplus);
  EXPECT_EQ(report.rank, 6);
  EXPECT_NE(report.reason.find("no strictly positive"), std::string::npos);
}

TEST(Omniplus, TwoDimensionalNullSpaceNeedsTheLp) {
  // Columns e1..e6, -(e1+...+e6)/2 twice plus a tilt: null space of dimension 2 where neither
  // SVD basis vector is positive but a combination is.
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(6, 8);
  F.leftCols(6).setIdentity();
  F.col(6) = -Eigen::VectorXd::Ones(6);
  F.col(7) = -Eigen::VectorXd::Ones(6);
  F(0, 7) = -2.0;
  const OmniplusReport report = check_omniplus(F);
  EXPECT_TRUE(report.omniplus) << report.reason;
  EXPECT_NEAR((F * report.null_vector).norm(), 0.0, 1e-9);
  EXPECT_GT(report.null_vector.minCoeff(), 0.0);
  EXPECT_NEAR(report.null_vector.maxCoeff(), 1.0, 1e-12);
}

TEST(Omniplus, HexarotorAndRankLossAreRefusedWithReason) {
  const OmniplusReport six = check_omniplus(Eigen::MatrixXd::Identity(6, 6));
  EXPECT_FALSE(six.omniplus);
  EXPECT_NE(six.reason.find("Cor. 2"), std::string::npos);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(6, 7);
  F.topLeftCorner(5, 5).setIdentity();
  F.col(5).head(5) = -Eigen::VectorXd::Ones(5);
  const OmniplusReport lost = check_omniplus(F);
  EXPECT_FALSE(lost.omniplus);
  EXPECT_EQ(lost.rank, 5);
  EXPECT_NE(lost.reason.find("rank(F) = 5"), std::string::npos);
}

}  // namespace
}  // namespace aerowrench
