// Wrench sets checked against hand-derived cases, the n = 6 inverse and Park & Kim's printed values.
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/box_lp.hpp"
#include "aerowrench/design/force_efficiency.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/design/wrench_set.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <cmath>
#include <random>

using namespace aerowrench;

namespace {

Design table1() { return read_design(source_path("design/designs/park_kim_table1.json")); }

}  // namespace

TEST(SmoothMax, Eq23OverestimatesByAtMostHalfSqrtEpsilon) {
  EXPECT_DOUBLE_EQ(smooth_max0(2.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(smooth_max0(-2.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(smooth_max0(0.0, 1e-6), 0.5e-3);
  for (double x = -3.0; x <= 3.0; x += 0.37) {
    const double s = smooth_max0(x, 1e-2);
    EXPECT_GE(s, std::max(0.0, x));
    EXPECT_LE(s - std::max(0.0, x), 0.05 + 1e-15);
  }
}

TEST(HyperplaneShifting, UnitCubeHasSixFacets) {
  const HyperplaneSet cube = hyperplane_shifting(Eigen::Matrix3d::Identity(),
                                                 Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_EQ(cube.subsets, 3);
  EXPECT_EQ(cube.dependent_subsets, 0);
  EXPECT_EQ(cube.rank, 3);
  ASSERT_EQ(cube.C.rows(), 6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d w(u(rng), u(rng), u(rng));
    const bool inside = (w.array() >= 0.0).all() && (w.array() <= 1.0).all();
    EXPECT_EQ(contains(cube, w), inside) << w.transpose();
  }
}

TEST(HyperplaneShifting, DependentSubsetsAreSkippedAndCounted) {
  Eigen::Matrix3d M;
  M << 1, 2, 0, 0, 0, 1, 0, 0, 0;  // columns 1 and 2 parallel: one dependent pair, rank 2
  const HyperplaneSet set =
      hyperplane_shifting(M, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_EQ(set.dependent_subsets, 1);
  EXPECT_EQ(set.C.rows(), 4);
  EXPECT_EQ(set.rank, 2);
  EXPECT_FALSE(contains(set, Eigen::Vector3d(0.5, 0.5, 0.0)));  // flat set: never "contains"
}

TEST(HyperplaneShifting, AlphaIsTwiceNChoose5AndMatchesInverseForHexarotor) {
  const Design d = table1();
  const Eigen::MatrixXd F = allocation_matrix(d);
  const HyperplaneSet aw = hyperplane_shifting(F, d.thrust_min_N(), d.thrust_max_N());
  EXPECT_EQ(aw.C.rows(), 12);
  EXPECT_EQ(aw.dependent_subsets, 0);
  const Eigen::MatrixXd Finv = F.inverse();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 28.0);
  int inside_count = 0;
  for (int k = 0; k < 500; ++k) {
    Eigen::VectorXd t(6);
    for (int i = 0; i < 6; ++i) t(i) = u(rng);
    const Wrench w = F * t;
    const Eigen::VectorXd back = Finv * w;
    const bool inside = (back.array() >= 0.0).all() && (back.array() <= 25.3095).all();
    inside_count += inside;
    EXPECT_EQ(contains(aw, w, 1e-9), inside);
  }
  EXPECT_GT(inside_count, 20);
}

TEST(RequiredWrench, SupportOfBallMatchesDenseSample) {
  const RequiredWrenchSet rw = park_kim_required_set(3.5, 9.81, 10.0, 45.0);
  EXPECT_DOUBLE_EQ(rw.hover(2), 3.5 * 9.81);
  ASSERT_EQ(rw.contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(rw.contacts[0](0), 45.0);
  const auto points = sample_required_set(rw, 20000);
  EXPECT_EQ(points.size(), 20002u);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int k = 0; k < 20; ++k) {
    Wrench c;
    for (int i = 0; i < 6; ++i) c(i) = g(rng);
    double sampled = -INFINITY;
    for (const auto& w : points) sampled = std::max(sampled, c.dot(w));
    EXPECT_LE(sampled, support(rw, c) + 1e-9);
    EXPECT_NEAR(sampled, support(rw, c), 2e-2 * c.head<3>().norm());
  }
  EXPECT_THROW(park_kim_required_set(3.5, 9.81, -1.0, 45.0), std::invalid_argument);
}

TEST(RequiredWrench, TableOneDesignContainsRwTotalUpToPrintedDigits) {
  const Design d = table1();
  const RequiredWrenchSet rw = park_kim_required_set(d.mass_kg, d.gravity_mps2, 10.0, 45.0);
  const double margin = containment_margin(
      hyperplane_shifting(allocation_matrix(d), d.thrust_min_N(), d.thrust_max_N()), rw);
  EXPECT_NEAR(margin, -1.9276e-4,
              1e-6);  // independent numpy computation; tight, rounded to 4 digits
  const double big = containment_margin(
      hyperplane_shifting(allocation_matrix(d), d.thrust_min_N(), d.thrust_max_N()),
      park_kim_required_set(d.mass_kg, d.gravity_mps2, 10.0, 60.0));
  EXPECT_LT(big, -1.0);
}

TEST(RequiredWrench, RankDeficientDesignNeverContains) {
  Design d = table1();
  for (auto& r : d.rotors) r.direction_B = Eigen::Vector3d::UnitZ();  // classic hexarotor: rank 4
  const HyperplaneSet aw =
      hyperplane_shifting(allocation_matrix(d), d.thrust_min_N(), d.thrust_max_N());
  EXPECT_EQ(aw.rank, 4);
  EXPECT_EQ(containment_margin(aw, park_kim_required_set(d.mass_kg, d.gravity_mps2, 0.0, 0.0)),
            -INFINITY);
}

TEST(BoxLp, SquareSystemGivesTheInverse) {
  const Design d = table1();
  const Eigen::MatrixXd F = allocation_matrix(d);
  const Wrench w = d.hover_wrench_B();
  const BoxLpResult lp =
      solve_box_lp(F, w, Eigen::VectorXd::Ones(6), d.thrust_min_N(), d.thrust_max_N());
  ASSERT_TRUE(lp.feasible);
  EXPECT_LT((lp.u - F.inverse() * w).norm(), 1e-9);
  Wrench too_much = w;
  too_much(2) = 200.0;
  EXPECT_FALSE(
      solve_box_lp(F, too_much, Eigen::VectorXd::Ones(6), d.thrust_min_N(), d.thrust_max_N())
          .feasible);
}

// A flat hexarotor (every v_i = e_3, rank F = 4) hovers with u_i = m g / 6: the LP works on the
// row space of F; a wrench outside range(F) (any horizontal force) stays infeasible.
TEST(BoxLp, RankDeficientFlatHexarotorHovers) {
  Design d = table1();
  for (auto& r : d.rotors) r.direction_B = Eigen::Vector3d::UnitZ();
  const Eigen::MatrixXd F = allocation_matrix(d);
  const double mg = d.mass_kg * d.gravity_mps2;
  const BoxLpResult lp = solve_box_lp(F, d.hover_wrench_B(), Eigen::VectorXd::Ones(6),
                                      d.thrust_min_N(), d.thrust_max_N());
  ASSERT_TRUE(lp.feasible);
  EXPECT_NEAR(lp.cost, mg, 1e-9);  // sum u_i = f_z for every allocation
  EXPECT_LT((F * lp.u - d.hover_wrench_B()).norm(), 1e-9);
  const ForceEfficiency eff = force_efficiency(d, {0, 0, mg});
  ASSERT_TRUE(eff.feasible);
  EXPECT_NEAR(eff.efficiency, 1.0, 1e-12);
  EXPECT_FALSE(force_efficiency(d, {1.0, 0, mg}).feasible);
  Eigen::MatrixXd zero =
      Eigen::MatrixXd::Zero(2, 3);  // rank 0: feasible only for w = 0, each u at its cheaper bound
  const BoxLpResult none = solve_box_lp(zero, Eigen::Vector2d::Zero(), Eigen::Vector3d(1, -1, 2),
                                        Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  ASSERT_TRUE(none.feasible);
  EXPECT_EQ(none.u, Eigen::Vector3d(0, 1, 0));
  EXPECT_FALSE(solve_box_lp(zero, Eigen::Vector2d(1, 0), Eigen::Vector3d::Ones(),
                            Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())
                   .feasible);
}

TEST(BoxLp, HandDerivedTwoVariableCase) {
  // min u1 + 2 u2 s.t. u1 + u2 = 1.5, 0 <= u <= 1: u = (1, 0.5), cost 2.
  Eigen::MatrixXd M(1, 2);
  M << 1, 1;
  const BoxLpResult lp = solve_box_lp(M, Eigen::VectorXd::Constant(1, 1.5), Eigen::Vector2d(1, 2),
                                      Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones());
  ASSERT_TRUE(lp.feasible);
  EXPECT_NEAR(lp.cost, 2.0, 1e-12);
  EXPECT_NEAR(lp.u(0), 1.0, 1e-12);
}

TEST(ForceEfficiency, TableOneMatchesThePaper) {
  Design d = table1();
  const double mg = d.mass_kg * d.gravity_mps2;
  // With the 4-digit printed directions rotors 2 and 5 need 25.30977 N > u_max at the contact
  // wrench (the same 2e-4 N shortfall as the containment margin): infeasible by a hair.
  EXPECT_FALSE(force_efficiency(d, {45, 0, mg}).feasible);
  for (auto& r : d.rotors) r.thrust_max_N += 1e-3;
  const ForceEfficiency hover = force_efficiency(d, {0, 0, mg});
  const ForceEfficiency contact = force_efficiency(d, {45, 0, mg});
  ASSERT_TRUE(hover.feasible);
  ASSERT_TRUE(contact.feasible);
  EXPECT_NEAR(hover.efficiency, 0.7610, 1e-4);    // Park & Kim Sec. V (4 printed digits)
  EXPECT_NEAR(contact.efficiency, 0.8245, 1e-4);  // 0.824556 here: the paper truncates
  EXPECT_NEAR(hover.thrust_N(0), 9.3109, 5e-3);   // Table I u_h1
  EXPECT_FALSE(force_efficiency(d, {200, 0, mg}).feasible);
}

TEST(ForceEfficiency, ExtentsMatchFigures6And7) {
  const Design d = table1();
  EXPECT_NEAR(force_extent(d, Eigen::Vector3d::UnitZ()), 107.8, 0.1);
  EXPECT_NEAR(force_extent(d, Eigen::Vector3d::UnitX()), 46.87, 0.02);
  EXPECT_NEAR(force_extent(d, -Eigen::Vector3d::UnitX()), 27.60, 0.02);
}

TEST(ForceEfficiency, ZeroTorqueReachEqualsInverseBound) {
  const Design d = table1();
  const Eigen::VectorXd per_newton =
      allocation_matrix(d).inverse().col(2);  // u for w = [0,0,1,0,0,0]
  double s = INFINITY;
  for (int i = 0; i < 6; ++i)
    if (per_newton(i) > 0) s = std::min(s, 25.3095 / per_newton(i));
  const auto reach = max_force_along(d, Eigen::Vector3d::UnitZ(), true);
  ASSERT_TRUE(reach.has_value());
  EXPECT_NEAR(*reach, s, 1e-6);
  const auto free_reach = max_force_along(d, Eigen::Vector3d::UnitZ(), false);
  ASSERT_TRUE(free_reach.has_value());
  EXPECT_GE(*free_reach, *reach - 1e-9);
  EXPECT_LE(*free_reach, force_extent(d, Eigen::Vector3d::UnitZ()) + 1e-9);
}
