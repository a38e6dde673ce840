// Rotor failure analysis, checked against a direct SVD of F with columns deleted, a Clp LP for the
// positive null vector and the parallelepiped containment margin computed by hand.
#include "aerowrench/optimise/rotor_failures.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/clp_lp.hpp"
#include "containment_by_hand.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

// F of the full design with the columns `failed` deleted (not through without_rotors).
Eigen::MatrixXd without_columns(const Eigen::MatrixXd& F, const std::vector<int>& failed) {
  Eigen::MatrixXd kept(6, F.cols() - static_cast<Eigen::Index>(failed.size()));
  Eigen::Index c = 0;
  for (Eigen::Index i = 0; i < F.cols(); ++i)
    if (std::find(failed.begin(), failed.end(), static_cast<int>(i)) == failed.end())
      kept.col(c++) = F.col(i);
  return kept;
}

double svd_cond(const Eigen::MatrixXd& F) {
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(F).singularValues();
  return s(0) / s(5);
}

// max t s.t. F b = 0, t <= b_i <= 1 by Clp: > 0 exactly when a strictly positive null vector exists.
double clp_positive_null_margin(const Eigen::MatrixXd& F) {
  const Eigen::Index n = F.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 + n, n + 1);
  A.topLeftCorner(6, n) = F;
  A.bottomLeftCorner(n, n).setIdentity();
  A.bottomRightCorner(n, 1).setConstant(-1.0);
  Eigen::VectorXd row_lo = Eigen::VectorXd::Zero(6 + n), row_hi = Eigen::VectorXd::Zero(6 + n);
  row_hi.tail(n).setConstant(INFINITY);
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(n + 1), col_lo(n + 1), col_hi(n + 1);
  cost(n) = -1.0;
  col_lo << Eigen::VectorXd::Constant(n, -INFINITY), -INFINITY;
  col_hi << Eigen::VectorXd::Ones(n), INFINITY;
  const LpResult lp = clp_minimise(A, row_lo, row_hi, cost, col_lo, col_hi);
  EXPECT_TRUE(lp.optimal);
  return lp.optimal ? lp.x(n) : NAN;
}

Design erased(Design d, int rotor) {
  d.rotors.erase(d.rotors.begin() + rotor);
  return d;
}

}  // namespace

// n = 7 is the least omniplus count (Tognon & Franchi Cor. 2): six rotors have null(F) = {0}.
TEST(RotorFailures, SevenRotorOmniplusDesignLosesOmniplusWithAnySingleFailure) {
  const Design d = test::reference_design("tognon_n7_optimised");
  const Eigen::MatrixXd F = allocation_matrix(d);
  ASSERT_TRUE(check_omniplus(F).omniplus);
  const std::vector<RotorFailure> single = rotor_failures(d, 1, std::nullopt);
  ASSERT_EQ(single.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    const RotorFailure& f = single[static_cast<std::size_t>(i)];
    EXPECT_EQ(f.failed_rotors, std::vector<int>{i});
    const Eigen::MatrixXd kept = without_columns(F, {i});
    EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(kept).rank(), 6) << "rotor " << i;
    EXPECT_EQ(f.rank_F, 6);
    EXPECT_NEAR(f.cond_F, svd_cond(kept), 1e-9 * svd_cond(kept)) << "rotor " << i;
    EXPECT_FALSE(f.omniplus) << "rotor " << i;
    EXPECT_FALSE(f.containment_margin_N.has_value());
    EXPECT_NEAR(clp_positive_null_margin(kept), 0.0, 1e-12);
    EXPECT_EQ(f.null_vector_min_entry, 0.0);
  }
  const std::vector<RotorFailure> pairs = rotor_failures(d, 2, std::nullopt);
  ASSERT_EQ(pairs.size(), 21u);  // C(7, 2)
  EXPECT_EQ(pairs.front().failed_rotors, (std::vector<int>{0, 1}));
  EXPECT_EQ(pairs.back().failed_rotors, (std::vector<int>{5, 6}));
  for (const RotorFailure& f : pairs) {
    EXPECT_FALSE(f.omniplus);
    EXPECT_EQ(f.cond_F, INFINITY);  // five columns cannot have rank 6
    EXPECT_EQ(f.rank_F, 5);
  }
}

// The shipped n = 8 design: cond of every 7-rotor set by a direct SVD, omniplus by a Clp LP.
TEST(RotorFailures, EightRotorDesignMatchesSvdAndClp) {
  const Design d = test::reference_design("tognon_n8_optimised");
  const Eigen::MatrixXd F = allocation_matrix(d);
  for (const RotorFailure& f : rotor_failures(d, 1, std::nullopt)) {
    const Eigen::MatrixXd kept = without_columns(F, f.failed_rotors);
    const double cond = svd_cond(kept), lp = clp_positive_null_margin(kept);
    EXPECT_NEAR(f.cond_F, cond, 1e-9 * cond) << "rotor " << f.failed_rotors[0];
    EXPECT_EQ(f.omniplus, lp > 1e-9) << "rotor " << f.failed_rotors[0];
    EXPECT_NEAR(f.null_vector_min_entry, lp, 1e-9);  // the same max-min LP, solved twice
    // The design is two balanced sets of four (even and odd indices): without rotor i the null
    // vector of the other seven is the indicator of the other parity, >= 0 but not > 0.
    Eigen::VectorXd other_parity = Eigen::VectorXd::Zero(8);
    for (int j = 1 - f.failed_rotors[0] % 2; j < 8; j += 2) other_parity(j) = 1.0;
    EXPECT_LT((F * other_parity).norm(), 1e-12);
    EXPECT_FALSE(f.omniplus);
  }
  // Six rotors left: null(F) = {0} at rank 6; a rank-5 remainder (sigma_6 / sigma_1 <= 1e-9) has
  // cond(F) = inf.
  const std::vector<RotorFailure> pairs = rotor_failures(d, 2, std::nullopt);
  ASSERT_EQ(pairs.size(), 28u);  // C(8, 2)
  int rank_deficient = 0;
  for (const RotorFailure& f : pairs) {
    const Eigen::MatrixXd kept = without_columns(F, f.failed_rotors);
    const double cond = svd_cond(kept);
    if (cond >= 1e9) {
      ++rank_deficient;
      EXPECT_EQ(f.rank_F, 5);
      EXPECT_EQ(f.cond_F, INFINITY);
    } else {
      EXPECT_EQ(f.rank_F, 6);
      EXPECT_NEAR(f.cond_F, cond, 1e-9 * cond);
    }
    EXPECT_FALSE(f.omniplus);
    // Rank 5 exactly when both failed rotors share a parity: the other balanced four remain.
    EXPECT_EQ(cond >= 1e9, f.failed_rotors[0] % 2 == f.failed_rotors[1] % 2);
  }
  EXPECT_EQ(rank_deficient, 12);  // 2 C(4, 2)
}

// With a task, each 6-rotor remainder of the n = 7 design is a parallelepiped: its containment
// margin is computed by hand from F^-1 (containment_by_hand.hpp), also with a thrust margin.
TEST(RotorFailures, ContainmentMarginPerRemovedRotorMatchesTheParallelepiped) {
  const Design d = test::reference_design("tognon_n7_optimised");
  const RequiredWrenchSet rw = park_kim_required_set(d.mass_kg, d.gravity_mps2, 1.0, 2.0);
  const double thrust_margin_N = 0.1;
  const std::vector<RotorFailure> plain = rotor_failures(d, 1, rw);
  const std::vector<RotorFailure> shrunk = rotor_failures(d, 1, rw, thrust_margin_N);
  for (int i = 0; i < 7; ++i) {
    const Design kept = erased(d, i);
    ASSERT_TRUE(plain[static_cast<std::size_t>(i)].containment_margin_N.has_value());
    EXPECT_NEAR(*plain[static_cast<std::size_t>(i)].containment_margin_N,
                parallelepiped_containment_margin(kept, rw), 1e-9)
        << "rotor " << i;
    Design box = kept;
    for (Rotor& r : box.rotors) {
      r.thrust_min_N += thrust_margin_N;
      r.thrust_max_N -= thrust_margin_N;
    }
    EXPECT_NEAR(*shrunk[static_cast<std::size_t>(i)].containment_margin_N,
                parallelepiped_containment_margin(box, rw), 1e-9)
        << "rotor " << i;
  }
  for (const RotorFailure& f : rotor_failures(d, 2, rw))
    EXPECT_EQ(*f.containment_margin_N, -INFINITY);  // five rotors
}

// Park & Kim's n = 6 design: any failure leaves rank 5, so RW_total is never inside AW.
TEST(RotorFailures, ParkKimHexarotorLosesContainmentWithAnyFailure) {
  const Design d = test::reference_design("park_kim_optimised");
  const Eigen::MatrixXd F = allocation_matrix(d);
  const RequiredWrenchSet rw = park_kim_required_set(d.mass_kg, d.gravity_mps2, 10.0, 45.0);
  for (const RotorFailure& f : rotor_failures(d, 1, rw)) {
    EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(without_columns(F, f.failed_rotors)).rank(), 5);
    EXPECT_EQ(f.rank_F, 5);
    EXPECT_EQ(f.cond_F, INFINITY);
    EXPECT_EQ(*f.containment_margin_N, -INFINITY);
  }
}

TEST(RotorFailures, BadRotorSetsAreRefusedNamingTheCause) {
  const Design d = test::reference_design("tognon_n7_optimised");
  EXPECT_EQ(without_rotors(d, {6, 0}).rotor_count(), 5);
  EXPECT_EQ(without_rotors(d, {2}).rotors[2].position_B_m, d.rotors[3].position_B_m);
  auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { without_rotors(d, {7}); }),
            "without_rotors: no rotor 7 in a 7-rotor design");
  EXPECT_EQ(message([&] { without_rotors(d, {1, 1}); }), "without_rotors: rotor 1 given twice");
  EXPECT_EQ(message([&] { rotor_failures(d, 7, std::nullopt); }),
            "rotor_failures: 7 failed rotors of 7 (need 1 <= failed < rotors)");
  EXPECT_EQ(message([&] { rotor_failures(d, 0, std::nullopt); }),
            "rotor_failures: 0 failed rotors of 7 (need 1 <= failed < rotors)");
}

// n = 8: null(F) is spanned by a positive p and some q, and without rotor r a null vector
// b = alpha p + gamma q with b_r = 0 is strictly positive only if r is the strict argmin or argmax
// of q_i / p_i; so at most two of the eight single failures keep omniplus, whatever the directions.
TEST(RotorFailures, AnEightRotorDesignKeepsOmniplusAfterAtMostTwoSingleFailures) {
  Design d = test::reference_design("tognon_n8_optimised");
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal(0.0, 1.0);
  int omniplus_designs = 0, most_kept = 0;
  for (int sample = 0; sample < 400; ++sample) {
    for (Rotor& rotor : d.rotors) {
      const double z = normal(rng), y = normal(rng);
      rotor.direction_B = Eigen::Vector3d(normal(rng), y, z).normalized();
    }
    const Eigen::MatrixXd F = allocation_matrix(d);
    if (!check_omniplus(F).omniplus || matrix_rank(F) != 6) continue;
    ++omniplus_designs;
    int kept = 0;
    for (int r = 0; r < 8; ++r) kept += clp_positive_null_margin(without_columns(F, {r})) > 1e-9;
    EXPECT_LE(kept, 2) << "sample " << sample;
    most_kept = std::max(most_kept, kept);
  }
  EXPECT_GT(omniplus_designs, 20);
  EXPECT_EQ(most_kept, 2);  // the bound is reached
}
