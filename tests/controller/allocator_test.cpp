// Allocators (allocator.hpp) against independent computations: brute force over active sets,
// KKT certificates, LU for n = 6, Prop. 4, the printed hover thrusts of Park & Kim Table I.
#include "aerowrench/controller/allocator.hpp"
#include "aerowrench/controller/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace aerowrench::controller {
namespace {

using test::balanced_n12;
using test::park_kim;
using test::random_omniplus;
using test::random_thrusts;
using test::tognon_n7;

Wrench to_wrench(const Eigen::VectorXd& v) { return Wrench(v); }

// min ||u|| s.t. F u = w, lo <= u <= hi by enumeration: for every assignment of each rotor to
// {free, at lower, at upper} with at least 6 free rotors, the minimum-norm u of the restricted
// equality problem; the smallest feasible one is the optimum (a generic w has at most n - 6 active
// bounds). Returns false when no assignment is feasible.
bool brute_force_min_norm(const Eigen::MatrixXd& F, const Eigen::VectorXd& w,
                          const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                          Eigen::VectorXd& best) {
  const int n = static_cast<int>(F.cols());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best_norm = std::numeric_limits<double>::infinity();
  for (int code = 0; code < combos; ++code) {
    Eigen::VectorXi state(n);
    int c = code, free_count = 0;
    for (int i = 0; i < n; ++i) {
      state[i] = c % 3;
      c /= 3;
      free_count += state[i] == 0;
    }
    if (free_count < 6) continue;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd Ff(6, free_count);
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (state[i] == 1) u[i] = lo[i];
      if (state[i] == 2) u[i] = hi[i];
      if (state[i] == 0) Ff.col(k++) = F.col(i);
    }
    const Eigen::VectorXd rhs = w - F * u;
    const Eigen::VectorXd uf = Ff.completeOrthogonalDecomposition().solve(rhs);
    if ((Ff * uf - rhs).norm() > 1e-8) continue;
    k = 0;
    bool feasible = true;
    for (int i = 0; i < n; ++i) {
      if (state[i] != 0) continue;
      u[i] = uf[k++];
      if (u[i] < lo[i] - 1e-10 || u[i] > hi[i] + 1e-10) feasible = false;
    }
    if (feasible && u.norm() < best_norm) {
      best_norm = u.norm();
      best = u;
    }
  }
  return std::isfinite(best_norm);
}

// KKT certificate of min 1/2 ||u||^2 s.t. F u = w, lo <= u <= hi: nu from the free rows, then
// u - F^T nu = 0 (free), >= 0 (at lower), <= 0 (at upper).
void expect_kkt_min_norm(const Eigen::MatrixXd& F, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(F.cols());
  std::vector<int> free_rows;
  for (int i = 0; i < n; ++i)
    if (u[i] > lo[i] + 1e-9 && u[i] < hi[i] - 1e-9) free_rows.push_back(i);
  ASSERT_GE(free_rows.size(), 6u);
  Eigen::MatrixXd A(free_rows.size(), 6);
  Eigen::VectorXd b(free_rows.size());
  for (std::size_t r = 0; r < free_rows.size(); ++r) {
    A.row(r) = F.col(free_rows[r]).transpose();
    b[r] = u[free_rows[r]];
  }
  const Eigen::VectorXd nu = A.completeOrthogonalDecomposition().solve(b);
  const Eigen::VectorXd mu = u - F.transpose() * nu;
  for (int i = 0; i < n; ++i) {
    if (u[i] <= lo[i] + 1e-9) {
      EXPECT_GE(mu[i], -1e-7) << "rotor " << i;
    } else if (u[i] >= hi[i] - 1e-9) {
      EXPECT_LE(mu[i], 1e-7) << "rotor " << i;
    } else {
      EXPECT_NEAR(mu[i], 0.0, 1e-7) << "rotor " << i;
    }
  }
}

void expect_within_bounds(const Design& d, const RotorVector& u) {
  ASSERT_EQ(u.size(), d.rotor_count());
  for (int i = 0; i < d.rotor_count(); ++i) {
    EXPECT_TRUE(std::isfinite(u[i]));
    EXPECT_GE(u[i], d.rotors[i].thrust_min_N) << "rotor " << i;
    EXPECT_LE(u[i], d.rotors[i].thrust_max_N) << "rotor " << i;
  }
}

TEST(AllocatorNames, RoundTripAndUnknownName) {
  for (AllocatorKind k : {AllocatorKind::kPseudoInverse, AllocatorKind::kNullSpaceShift,
                          AllocatorKind::kBoundedMinNorm, AllocatorKind::kWeightedLeastSquares})
    EXPECT_EQ(parse_allocator_kind(to_string(k)), k);
  EXPECT_EQ(parse_allocator_kind("bounded_min_norm"), AllocatorKind::kBoundedMinNorm);
  try {
    parse_allocator_kind("qp");
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("'qp'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("null_space_shift"), std::string::npos);
  }
}

TEST(AllocatorFactory, RejectsDesignsTheKindCannotServe) {
  // Park & Kim's hexarotor has no null space: not omniplus.
  try {
    make_allocator(park_kim(), AllocatorKind::kNullSpaceShift);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("omniplus"), std::string::npos);
  }
  Design quad = park_kim();
  quad.rotors.resize(4);
  quad.hover_thrust_N.resize(0);
  for (Rotor& r : quad.rotors) r.direction_B = Eigen::Vector3d::UnitZ();
  try {
    make_allocator(quad, AllocatorKind::kBoundedMinNorm);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("rank"), std::string::npos);
  }
  AllocatorParams bad;
  bad.torque_weight = -1.0;
  EXPECT_THROW(make_allocator(tognon_n7(), AllocatorKind::kWeightedLeastSquares, bad),
               ControllerError);
  EXPECT_EQ(make_allocator(tognon_n7(), AllocatorKind::kBoundedMinNorm)->kind(),
            AllocatorKind::kBoundedMinNorm);
}

// Random wrenches inside the available set (w = F u, u in the box): the exact allocator reproduces w.
TEST(BoundedMinNorm, ReproducesWrenchesInsideTheAvailableSet) {
  for (const Design& d : {tognon_n7(), random_omniplus(8), park_kim(), balanced_n12()}) {
    SCOPED_TRACE(d.name);
    auto alloc = make_allocator(d, AllocatorKind::kBoundedMinNorm);
    const Eigen::MatrixXd F = allocation_matrix(d);
    std::mt19937 rng(7);
    AllocationResult r;
    for (int trial = 0; trial < 200; ++trial) {
      const Wrench w = to_wrench(F * random_thrusts(d, rng));
      alloc->allocate(w, r);
      EXPECT_EQ(r.status, AllocationStatus::kExact);
      EXPECT_LE((F * Eigen::VectorXd(r.thrust_N) - w).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LE((r.wrench_B - w).cwiseAbs().maxCoeff(), 1e-9);
      expect_within_bounds(d, r.thrust_N);
    }
  }
}

TEST(BoundedMinNorm, MatchesBruteForceOverActiveSets) {
  for (const Design& d : {tognon_n7(), random_omniplus(8)}) {
    SCOPED_TRACE(d.name);
    auto alloc = make_allocator(d, AllocatorKind::kBoundedMinNorm);
    const Eigen::MatrixXd F = allocation_matrix(d);
    std::mt19937 rng(11);
    AllocationResult r;
    int with_active_upper = 0;
    for (int trial = 0; trial < 300; ++trial) {
      // Alternate light and heavy wrenches so that lower and upper bounds both become active.
      const double hi_frac = trial % 2 == 0 ? 0.4 : 1.0;
      const double lo_frac = trial % 2 == 0 ? 0.0 : 0.8;
      const Eigen::VectorXd w = F * random_thrusts(d, rng, lo_frac, hi_frac);
      Eigen::VectorXd expected;
      ASSERT_TRUE(brute_force_min_norm(F, w, d.thrust_min_N(), d.thrust_max_N(), expected));
      alloc->allocate(to_wrench(w), r);
      ASSERT_EQ(r.status, AllocationStatus::kExact);
      EXPECT_NEAR(Eigen::VectorXd(r.thrust_N).norm(), expected.norm(),
                  1e-9 * (1.0 + expected.norm()));
      EXPECT_LE((Eigen::VectorXd(r.thrust_N) - expected).cwiseAbs().maxCoeff(), 1e-7);
      expect_kkt_min_norm(F, r.thrust_N, d.thrust_min_N(), d.thrust_max_N());
      for (int i = 0; i < d.rotor_count(); ++i)
        with_active_upper += r.thrust_N[i] >= d.rotors[i].thrust_max_N - 1e-9;
    }
    // With n = 7 the null space is a line: an upper bound binds only when the feasible segment is a
    // point, so only n >= 8 exercises the upper bounds here.
    if (d.rotor_count() >= 8) {
      EXPECT_GT(with_active_upper, 0) << "no case exercised an upper bound";
    }
  }
}

TEST(BoundedMinNorm, KktHoldsForTheBalancedTwelveRotorDesign) {
  const Design d = balanced_n12();
  auto alloc = make_allocator(d, AllocatorKind::kBoundedMinNorm);
  const Eigen::MatrixXd F = allocation_matrix(d);
  std::mt19937 rng(3);
  AllocationResult r;
  for (int trial = 0; trial < 200; ++trial) {
    alloc->allocate(to_wrench(F * random_thrusts(d, rng)), r);
    ASSERT_EQ(r.status, AllocationStatus::kExact);
    expect_kkt_min_norm(F, r.thrust_N, d.thrust_min_N(), d.thrust_max_N());
  }
}

// n = 6: F is square and invertible, the allocation is the unique F^-1 w.
TEST(BoundedMinNorm, SixRotorsGiveTheUniqueSolution) {
  const Design d = park_kim();
  const Eigen::MatrixXd F = allocation_matrix(d);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(F);
  auto bounded = make_allocator(d, AllocatorKind::kBoundedMinNorm);
  auto pinv = make_allocator(d, AllocatorKind::kPseudoInverse);
  std::mt19937 rng(5);
  AllocationResult a, b;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd u = random_thrusts(d, rng);
    const Eigen::VectorXd w = F * u;
    bounded->allocate(to_wrench(w), a);
    pinv->allocate(to_wrench(w), b);
    EXPECT_EQ(a.status, AllocationStatus::kExact);
    EXPECT_EQ(b.status, AllocationStatus::kExact);
    EXPECT_LE((Eigen::VectorXd(a.thrust_N) - lu.solve(w)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((Eigen::VectorXd(b.thrust_N) - u).cwiseAbs().maxCoeff(), 1e-9);
  }
  // Park & Kim Table I: hover at [0, 0, m g, 0, 0, 0] needs the printed u_h (4 decimals).
  bounded->allocate(d.hover_wrench_B(), a);
  ASSERT_EQ(d.hover_thrust_N.size(), 6);
  EXPECT_LE((Eigen::VectorXd(a.thrust_N) - d.hover_thrust_N).cwiseAbs().maxCoeff(), 0.02);
}

// Tognon Prop. 4: for an omniplus design F^+ w always has a negative entry.
TEST(PseudoInverse, Proposition4NegativeEntryForOmniplusDesigns) {
  for (const Design& d : {tognon_n7(), random_omniplus(8), balanced_n12()}) {
    SCOPED_TRACE(d.name);
    const Eigen::MatrixXd F = allocation_matrix(d);
    const Eigen::MatrixXd F_pinv = F.completeOrthogonalDecomposition().pseudoInverse();
    auto alloc = make_allocator(d, AllocatorKind::kPseudoInverse);
    std::mt19937 rng(13);
    std::normal_distribution<double> normal(0.0, 10.0);
    AllocationResult r;
    for (int trial = 0; trial < 500; ++trial) {
      Wrench w;
      for (int k = 0; k < 6; ++k) w[k] = normal(rng);
      const Eigen::VectorXd u_star = F_pinv * w;
      EXPECT_LT(u_star.minCoeff(), 0.0);
      alloc->allocate(w, r);
      EXPECT_EQ(r.status, AllocationStatus::kSaturated);  // the negative entry had to be clipped
      EXPECT_LE((Eigen::VectorXd(r.thrust_N) -
                 u_star.cwiseMax(d.thrust_min_N()).cwiseMin(d.thrust_max_N()))
                    .cwiseAbs()
                    .maxCoeff(),
                1e-9);
      EXPECT_LE((r.wrench_B - F * Eigen::VectorXd(r.thrust_N)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// Tognon Problem 2: u° = F^+ w + lambda° b, lambda° from eq. 12; b = 1 for a balanced design.
TEST(NullSpaceShift, FollowsEquations12And13) {
  for (const Design& d : {tognon_n7(), random_omniplus(8), balanced_n12()}) {
    SCOPED_TRACE(d.name);
    const Eigen::MatrixXd F = allocation_matrix(d);
    const Eigen::MatrixXd F_pinv = F.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::VectorXd b =
        is_balanced(F) ? Eigen::VectorXd::Ones(d.rotor_count()) : check_omniplus(F).null_vector;
    if (d.name == "balanced-n12") {
      ASSERT_TRUE(is_balanced(F));
    }
    ASSERT_GT(b.minCoeff(), 0.0);
    ASSERT_LT((F * b).norm(), 1e-9);
    auto alloc = make_allocator(d, AllocatorKind::kNullSpaceShift);
    std::mt19937 rng(17);
    AllocationResult r;
    int exact = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::VectorXd w = F * random_thrusts(d, rng, 0.0, 0.6);
      const Eigen::VectorXd u_star = F_pinv * w;
      const double lambda = ((d.thrust_min_N() - u_star).array() / b.array()).maxCoeff();
      EXPECT_GT(lambda, 0.0);
      const Eigen::VectorXd expected = u_star + lambda * b;
      alloc->allocate(to_wrench(w), r);
      const bool within = (expected.array() <= d.thrust_max_N().array()).all();
      EXPECT_EQ(r.status, within ? AllocationStatus::kExact : AllocationStatus::kSaturated);
      EXPECT_LE(
          (Eigen::VectorXd(r.thrust_N) - expected.cwiseMin(d.thrust_max_N())).cwiseAbs().maxCoeff(),
          1e-9);
      EXPECT_NEAR(Eigen::VectorXd(r.thrust_N).minCoeff(), d.thrust_min_N().minCoeff(), 1e-9);
      if (within) {
        ++exact;
        EXPECT_LE((r.wrench_B - to_wrench(w)).cwiseAbs().maxCoeff(), 1e-9);
      }
    }
    EXPECT_GT(exact, 100);
  }
}

// Problem 2 restricts Problem 1: the exact bounded allocation never has a larger norm. For n = 7 the
// null space is the line of b, so both coincide while thrust_max is not reached; with n >= 8 the
// bounded allocation is strictly smaller in some cases.
TEST(BoundedMinNorm, NormNeverAboveNullSpaceShift) {
  for (const Design& d : {tognon_n7(), random_omniplus(8), balanced_n12()}) {
    SCOPED_TRACE(d.name);
    const Eigen::MatrixXd F = allocation_matrix(d);
    auto shift = make_allocator(d, AllocatorKind::kNullSpaceShift);
    auto bounded = make_allocator(d, AllocatorKind::kBoundedMinNorm);
    std::mt19937 rng(19);
    AllocationResult a2, a3;
    int strictly_smaller = 0, compared = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Wrench w = to_wrench(F * random_thrusts(d, rng, 0.0, 0.6));
      shift->allocate(w, a2);
      bounded->allocate(w, a3);
      ASSERT_EQ(a3.status, AllocationStatus::kExact);
      if (a2.status != AllocationStatus::kExact) continue;
      ++compared;
      EXPECT_LE(a3.thrust_N.norm(), a2.thrust_N.norm() + 1e-12);
      strictly_smaller += a3.thrust_N.norm() < a2.thrust_N.norm() - 1e-6;
    }
    EXPECT_GT(compared, 100);
    if (d.rotor_count() >= 8) {
      EXPECT_GT(strictly_smaller, 0);
    } else {
      EXPECT_EQ(strictly_smaller, 0);
    }
  }
}

// KKT certificate of min 1/2 ||W (F u - w)||^2 + eps/2 ||u||^2 over the box: g = F^T W^2 (F u - w) + eps u
// is 0 on free rotors, >= 0 at the lower bound, <= 0 at the upper bound.
void expect_kkt_weighted(const Design& d, const AllocatorParams& p, const Wrench& w,
                         const RotorVector& u) {
  const Eigen::MatrixXd F = allocation_matrix(d);
  Eigen::VectorXd w2(6);
  w2 << Eigen::Vector3d::Constant(p.force_weight * p.force_weight),
      Eigen::Vector3d::Constant(p.torque_weight * p.torque_weight);
  const Eigen::MatrixXd H = F.transpose() * w2.asDiagonal() * F;
  const double eps = p.regularisation * H.trace();
  const Eigen::VectorXd uu = u;
  const Eigen::VectorXd g = F.transpose() * w2.asDiagonal() * (F * uu - w) + eps * uu;
  const double tol = 1e-7 * (1.0 + H.norm());
  for (int i = 0; i < d.rotor_count(); ++i) {
    if (uu[i] <= d.rotors[i].thrust_min_N + 1e-12) {
      EXPECT_GE(g[i], -tol) << "rotor " << i;
    } else if (uu[i] >= d.rotors[i].thrust_max_N - 1e-12) {
      EXPECT_LE(g[i], tol) << "rotor " << i;
    } else {
      EXPECT_NEAR(g[i], 0.0, tol) << "rotor " << i;
    }
  }
}

TEST(OutsideAvailableSet, ClosestWrenchWithTorquePriorityNeverNaN) {
  const AllocatorParams params;
  for (const Design& d : {tognon_n7(), random_omniplus(8), park_kim()}) {
    SCOPED_TRACE(d.name);
    auto bounded = make_allocator(d, AllocatorKind::kBoundedMinNorm, params);
    auto wls = make_allocator(d, AllocatorKind::kWeightedLeastSquares, params);
    double total_thrust = d.thrust_max_N().sum();
    std::mt19937 rng(23);
    std::normal_distribution<double> normal(0.0, 1.0);
    AllocationResult a, b;
    for (int trial = 0; trial < 100; ++trial) {
      // Far more force than all rotors together can give, a small torque they can give.
      Wrench w;
      w.head<3>() =
          Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized() * 2.0 * total_thrust;
      w.tail<3>() = 0.05 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      bounded->allocate(w, a);
      wls->allocate(w, b);
      EXPECT_EQ(a.status, AllocationStatus::kSaturated);
      EXPECT_EQ(b.status, AllocationStatus::kSaturated);
      expect_within_bounds(d, a.thrust_N);
      EXPECT_LE((Eigen::VectorXd(a.thrust_N) - Eigen::VectorXd(b.thrust_N)).cwiseAbs().maxCoeff(),
                1e-9);
      expect_kkt_weighted(d, params, w, a.thrust_N);
      // Torque first: its error stays far below the force error.
      const double torque_error = (a.wrench_B - w).tail<3>().norm();
      const double force_error = (a.wrench_B - w).head<3>().norm();
      EXPECT_LT(torque_error, 0.05 * force_error);
    }
    Wrench nan_w = Wrench::Zero();
    nan_w[2] = std::numeric_limits<double>::quiet_NaN();
    for (AllocatorKind k : {AllocatorKind::kPseudoInverse, AllocatorKind::kBoundedMinNorm,
                            AllocatorKind::kWeightedLeastSquares}) {
      make_allocator(d, k)->allocate(nan_w, a);
      EXPECT_EQ(a.status, AllocationStatus::kSaturated);
      EXPECT_TRUE(a.thrust_N.allFinite() && a.wrench_B.allFinite());
      EXPECT_LE((Eigen::VectorXd(a.thrust_N) - d.thrust_min_N()).norm(), 0.0);
    }
  }
}

// Inside the available set the weighted least squares is exact up to its regularisation.
TEST(WeightedLeastSquares, ExactInsideTheAvailableSet) {
  for (const Design& d : {tognon_n7(), random_omniplus(8), park_kim()}) {
    SCOPED_TRACE(d.name);
    const Eigen::MatrixXd F = allocation_matrix(d);
    const AllocatorParams params;
    auto wls = make_allocator(d, AllocatorKind::kWeightedLeastSquares, params);
    std::mt19937 rng(29);
    AllocationResult r;
    for (int trial = 0; trial < 200; ++trial) {
      const Wrench w = to_wrench(F * random_thrusts(d, rng, 0.1, 0.9));
      wls->allocate(w, r);
      EXPECT_EQ(r.status, AllocationStatus::kExact);
      EXPECT_LE((r.wrench_B - w).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + w.cwiseAbs().maxCoeff()));
      expect_within_bounds(d, r.thrust_N);
      expect_kkt_weighted(d, params, w, r.thrust_N);
    }
  }
}

}  // namespace
}  // namespace aerowrench::controller
