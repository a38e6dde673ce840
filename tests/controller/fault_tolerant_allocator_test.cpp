// FaultTolerantAllocator (fault_tolerant_allocator.hpp) against independent computations: the
// columns of allocation_matrix() taken by hand, an SVD null vector of the healthy columns for the
// full-actuation test, and the minimum-norm point of the one-dimensional solution line
// u = A^+ b + lambda n within the thrust box for the expected thrusts.
#include "aerowrench/controller/fault_tolerant_allocator.hpp"

#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/flight_controller.hpp"
#include "allocation_counter.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace aerowrench::controller {
namespace {

struct Healthy {
  Eigen::MatrixXd F;   // 6 x m: the columns of the healthy rotors
  Eigen::VectorXd lo;  // actual-thrust limits h_i [u_min_i, u_max_i]
  Eigen::VectorXd hi;
  std::vector<int> index;
};

Healthy healthy_columns(const Design& d, const Eigen::VectorXd& h) {
  const Eigen::MatrixXd F = allocation_matrix(d);
  Healthy out;
  for (int i = 0; i < d.rotor_count(); ++i)
    if (h[i] > 0.0) out.index.push_back(i);
  const int m = static_cast<int>(out.index.size());
  out.F.resize(6, m);
  out.lo.resize(m);
  out.hi.resize(m);
  for (int k = 0; k < m; ++k) {
    const int i = out.index[k];
    out.F.col(k) = F.col(i);
    out.lo[k] = h[i] * d.rotors[i].thrust_min_N;
    out.hi[k] = h[i] * d.rotors[i].thrust_max_N;
  }
  return out;
}

// min ||t|| s.t. A t = b, lo <= t <= hi when null(A) is one-dimensional: t = A^+ b + lambda n with
// A^+ b orthogonal to n, so lambda is the point of the feasible interval closest to 0. False when
// the interval is empty.
bool min_norm_on_line(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi, Eigen::VectorXd& t) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  EXPECT_EQ(svd.rank(), A.rows());
  EXPECT_EQ(A.cols() - A.rows(), 1);
  const Eigen::VectorXd t0 = A.completeOrthogonalDecomposition().solve(b);
  const Eigen::VectorXd n = svd.matrixV().col(A.cols() - 1);
  double lmin = -std::numeric_limits<double>::infinity(), lmax = -lmin;
  for (int k = 0; k < A.cols(); ++k) {
    const double a = (lo[k] - t0[k]) / n[k], c = (hi[k] - t0[k]) / n[k];
    lmin = std::max(lmin, std::min(a, c));
    lmax = std::min(lmax, std::max(a, c));
  }
  if (lmin > lmax) return false;
  t = t0 + std::clamp(0.0, lmin, lmax) * n;
  return true;
}

// F diag(h) u from the design's columns.
Wrench produced(const Design& d, const Eigen::VectorXd& h, const RotorVector& u) {
  const Eigen::MatrixXd F = allocation_matrix(d);
  Wrench w = Wrench::Zero();
  for (int i = 0; i < d.rotor_count(); ++i) w += F.col(i) * h[i] * u[i];
  return w;
}

Wrench request(const Design& d) {
  Wrench w = d.hover_wrench_B();
  w.tail<3>() << 0.05, -0.03, 0.02;
  return w;
}

// On this n = 8 design no seven rotors keep a strictly positive null vector, so every single
// failure is degraded (and hover is out of reach); rank 6 remains, and a reachable w (the wrench
// of the seven rotors at mid-range thrust) is still produced exactly.
TEST(FaultTolerantAllocator, OneFailedRotorOnN8ReproducesAReachableWrenchWithTheSevenOthers) {
  const Design d = test::reference_design("tognon_n8_optimised");
  int exact_count = 0;
  for (int failed = 0; failed < 8; ++failed) {
    Eigen::VectorXd h = Eigen::VectorXd::Ones(8);
    h[failed] = 0.0;
    const Healthy H = healthy_columns(d, h);
    const Wrench w = H.F * (0.5 * (H.lo + H.hi));
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(H.F, Eigen::ComputeFullV);
    const Eigen::VectorXd n = svd.matrixV().col(6);
    const bool positive =
        svd.rank() == 6 && ((n.array() > 1e-9).all() || (n.array() < -1e-9).all());
    FaultTolerantAllocator a(d, AllocatorKind::kBoundedMinNorm, {});
    a.set_rotor_health(h);
    AllocationResult r;
    a.allocate(w, r);
    ASSERT_TRUE(r.thrust_N.allFinite());
    EXPECT_EQ(r.thrust_N[failed], d.rotors[failed].thrust_min_N);
    EXPECT_EQ(svd.rank(), 6);
    EXPECT_EQ(a.actuation_state(), positive ? ActuationState::kFull : ActuationState::kDegraded)
        << failed;
    Eigen::VectorXd t;
    if (!min_norm_on_line(H.F, w, H.lo, H.hi, t)) {
      EXPECT_EQ(r.status, AllocationStatus::kSaturated) << failed;
      continue;
    }
    ++exact_count;
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(r.thrust_N[H.index[k]], t[k], 1e-9) << failed;
    EXPECT_LT((produced(d, h, r.thrust_N) - w).cwiseAbs().maxCoeff(), 1e-9) << failed;
    EXPECT_LT((r.wrench_B - w).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(r.status, AllocationStatus::kExact);
  }
  EXPECT_EQ(exact_count, 8);
}

TEST(FaultTolerantAllocator, HalfHealthDoublesTheCommandWithinLimits) {
  const Design d = test::reference_design("tognon_n8_optimised");
  const Wrench w = d.hover_wrench_B();
  for (AllocatorKind kind : {AllocatorKind::kBoundedMinNorm, AllocatorKind::kPseudoInverse,
                             AllocatorKind::kNullSpaceShift}) {
    FaultTolerantAllocator a(d, kind, {});
    AllocationResult healthy, half;
    a.allocate(w, healthy);
    Eigen::VectorXd h = Eigen::VectorXd::Ones(8);
    h[2] = 0.5;
    a.set_rotor_health(h);
    a.allocate(w, half);
    EXPECT_EQ(a.actuation_state(), ActuationState::kFull);
    // The healthy answer's actual thrust of rotor 3 lies in the halved limits, so it stays optimal
    // and rotor 3 is commanded twice as much (5.78 N -> 11.55 N at hover).
    ASSERT_LE(healthy.thrust_N[2], 0.5 * d.rotors[2].thrust_max_N);
    ASSERT_GE(healthy.thrust_N[2], 0.5 * d.rotors[2].thrust_min_N);
    EXPECT_NEAR(half.thrust_N[2], 2.0 * healthy.thrust_N[2], 1e-9) << to_string(kind);
    for (int i : {0, 1, 3, 4, 5, 6, 7})
      EXPECT_NEAR(half.thrust_N[i], healthy.thrust_N[i], 1e-9) << to_string(kind);
    EXPECT_LT((produced(d, h, half.thrust_N) - half.wrench_B).cwiseAbs().maxCoeff(), 1e-9);
    if (healthy.status == AllocationStatus::kExact) {
      EXPECT_LT((half.wrench_B - w).cwiseAbs().maxCoeff(), 1e-9) << to_string(kind);
    }
  }
}

TEST(FaultTolerantAllocator, AnyFailureOnN7GivesUpYawAndKeepsForceAndRollPitch) {
  const Design d = test::reference_design("tognon_n7_optimised");
  const Wrench w = request(d);
  int kept_count = 0;
  for (int failed = 0; failed < 7; ++failed) {
    Eigen::VectorXd h = Eigen::VectorXd::Ones(7);
    h[failed] = 0.0;
    FaultTolerantAllocator a(d, AllocatorKind::kBoundedMinNorm, {});
    a.set_rotor_health(h);
    AllocationResult r;
    a.allocate(w, r);
    // Six columns have no null vector at all, so none is strictly positive.
    EXPECT_EQ(a.actuation_state(), ActuationState::kDegraded) << failed;
    ASSERT_TRUE(r.thrust_N.allFinite() && r.wrench_B.allFinite());
    EXPECT_EQ(r.thrust_N[failed], d.rotors[failed].thrust_min_N);
    const Healthy H = healthy_columns(d, h);
    const Wrench got = produced(d, h, r.thrust_N);
    EXPECT_LT((r.wrench_B - got).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(r.status, AllocationStatus::kSaturated);
    Eigen::VectorXd t;
    if (!min_norm_on_line(H.F.topRows(5), w.head<5>(), H.lo, H.hi, t)) continue;
    ++kept_count;
    // The regularisation eps ||t||^2 moves t by about 1e-6 N along the solution line.
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(r.thrust_N[H.index[k]], t[k], 1e-5) << failed;
    EXPECT_LT((got.head<5>() - w.head<5>()).cwiseAbs().maxCoeff(), 1e-6) << failed;
  }
  EXPECT_GE(kept_count, 4);
}

TEST(FaultTolerantAllocator, NoHealthyRotorCommandsThrustMin) {
  const Design d = test::reference_design("tognon_n7_optimised");
  FaultTolerantAllocator a(d, AllocatorKind::kWeightedLeastSquares, {});
  a.set_rotor_health(RotorVector::Zero(7));
  AllocationResult r;
  a.allocate(d.hover_wrench_B(), r);
  EXPECT_EQ(a.actuation_state(), ActuationState::kNone);
  EXPECT_EQ(r.thrust_N, RotorVector(d.thrust_min_N()));
  EXPECT_EQ(r.wrench_B, Wrench::Zero());
  EXPECT_EQ(r.status, AllocationStatus::kSaturated);
}

TEST(FaultTolerantAllocator, RefusesHealthOutsideTheUnitIntervalNamingTheRotor) {
  const Design d = test::reference_design("tognon_n8_optimised");
  FaultTolerantAllocator a(d, AllocatorKind::kBoundedMinNorm, {});
  for (double bad : {std::nan(""), -0.1, 1.5, std::numeric_limits<double>::infinity()}) {
    RotorVector h = RotorVector::Ones(8);
    h[2] = bad;
    try {
      a.set_rotor_health(h);
      ADD_FAILURE() << bad;
    } catch (const ControllerError& e) {
      EXPECT_NE(std::string(e.what()).find("rotor_health[3] must be in [0, 1]"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(a.rotor_health(), RotorVector::Ones(8));
    EXPECT_EQ(a.actuation_state(), ActuationState::kFull);
  }
  EXPECT_THROW(a.set_rotor_health(RotorVector::Ones(7)), ControllerError);
}

TEST(FaultTolerantAllocator, AllocatesWithoutHeapAndRecoversWhenHealthReturns) {
  const Design d = test::reference_design("tognon_n7_optimised");
  FaultTolerantAllocator a(d, AllocatorKind::kBoundedMinNorm, {});
  const auto plain = make_allocator(d, AllocatorKind::kBoundedMinNorm);
  AllocationResult r, expected;
  RotorVector h = RotorVector::Ones(7);
  h[4] = 0.0;
  a.set_rotor_health(h);
  const long before = test::allocation_count();
  for (int k = 0; k < 50; ++k) a.allocate(request(d) * (1.0 + 0.01 * k), r);
  EXPECT_EQ(test::allocation_count() - before, 0);
  a.set_rotor_health(RotorVector::Ones(7));
  EXPECT_EQ(a.actuation_state(), ActuationState::kFull);
  a.allocate(request(d), r);
  plain->allocate(request(d), expected);
  EXPECT_EQ(r.thrust_N, expected.thrust_N);
}

TEST(FaultTolerantAllocator, FlightControllerReportsTheActuationState) {
  const Design d = test::reference_design("tognon_n7_optimised");
  FlightController fc(d, FlightControllerParams());
  EXPECT_EQ(fc.step(0.0, 0.001, ControllerSensors()).actuation, ActuationState::kFull);
  RotorVector h = RotorVector::Ones(7);
  h[0] = 0.0;
  fc.set_rotor_health(h);
  const ControllerCommand c = fc.step(0.001, 0.001, ControllerSensors());
  EXPECT_EQ(c.actuation, ActuationState::kDegraded);
  EXPECT_TRUE(c.thrust_cmd_N.allFinite());
  EXPECT_EQ(c.thrust_cmd_N[0], d.rotors[0].thrust_min_N);
  EXPECT_STREQ(to_string(c.actuation), "degraded");
}

}  // namespace
}  // namespace aerowrench::controller
