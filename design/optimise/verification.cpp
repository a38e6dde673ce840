#include "aerowrench/optimise/verification.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/wrench_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aerowrench::optimise {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Variables [u; t]; rows: F u = w (w set per solve), u_i - t >= lo_i, u_i + t <= hi_i; min -t.
ClpLp margin_lp(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const Eigen::Index n = F.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 + 2 * n, n + 1);
  Eigen::VectorXd row_lo = Eigen::VectorXd::Zero(6 + 2 * n),
                  row_hi = Eigen::VectorXd::Zero(6 + 2 * n);
  A.topLeftCorner(6, n) = F;
  for (Eigen::Index i = 0; i < n; ++i) {
    A(6 + i, i) = 1.0;
    A(6 + i, n) = -1.0;
    row_lo(6 + i) = lo(i);
    row_hi(6 + i) = kInf;
    A(6 + n + i, i) = 1.0;
    A(6 + n + i, n) = 1.0;
    row_lo(6 + n + i) = -kInf;
    row_hi(6 + n + i) = hi(i);
  }
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(n + 1);
  cost(n) = -1.0;
  const Eigen::VectorXd col_lo = Eigen::VectorXd::Constant(n + 1, -kInf),
                        col_hi = Eigen::VectorXd::Constant(n + 1, kInf);
  return ClpLp(A, row_lo, row_hi, cost, col_lo, col_hi);
}

}  // namespace

ThrustMarginLp::ThrustMarginLp(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo,
                               const Eigen::VectorXd& hi)
    : lp_(margin_lp(F, lo, hi)), rotors_(F.cols()) {}

double ThrustMarginLp::margin(const Eigen::Matrix<double, 6, 1>& w) {
  for (int r = 0; r < 6; ++r) lp_.set_row_bounds(r, w(r), w(r));
  const LpResult lp = lp_.solve();
  return lp.optimal ? lp.x(rotors_) : -kInf;
}

double thrust_margin(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                     const Eigen::Matrix<double, 6, 1>& w) {
  return ThrustMarginLp(F, lo, hi).margin(w);
}

VerificationReport verify_design(const Design& design, const RequiredWrenchSet& rw,
                                 const VerificationOptions& options) {
  VerificationReport report;
  const Eigen::MatrixXd F = allocation_matrix(design);
  report.rank = matrix_rank(F);
  report.cond_F = condition_number(F);
  const Eigen::VectorXd margin = Eigen::VectorXd::Constant(F.cols(), options.thrust_margin_N);
  const HyperplaneSet aw =
      hyperplane_shifting(F, design.thrust_min_N() + margin, design.thrust_max_N() - margin);
  report.containment_margin_N = containment_margin(aw, rw);
  report.facets = static_cast<int>(aw.C.rows());
  report.dependent_subsets = aw.dependent_subsets;
  if (report.rank < 6 || !(report.cond_F <= options.max_condition)) {
    std::ostringstream why;
    why << "rank check failed: rank " << report.rank << ", cond(F) " << report.cond_F;
    report.reason = why.str();
    return report;
  }
  ThrustMarginLp lp(F, design.thrust_min_N(), design.thrust_max_N());
  report.min_thrust_margin_N = kInf;
  for (const auto& w : sample_required_set(rw, options.ball_samples)) {
    const double t = lp.margin(w);
    ++report.points;
    if (t < options.thrust_margin_N - options.thrust_tolerance_N) ++report.failed_points;
    report.min_thrust_margin_N = std::min(report.min_thrust_margin_N, t);
  }
  std::ostringstream why;
  if (aw.dependent_subsets > 0)
    why << "exact containment check impossible: " << aw.dependent_subsets
        << " column subsets are linearly dependent";
  else if (!(report.containment_margin_N >= -options.margin_tolerance_N))
    why << "RW_total is not inside AW"
        << (options.thrust_margin_N > 0.0 ? " with the thrust margin" : "")
        << ": exact containment margin " << report.containment_margin_N << " N";
  else if (report.failed_points > 0)
    why << report.failed_points << " of " << report.points
        << " required wrenches are outside AW (LP thrust margin " << report.min_thrust_margin_N
        << " N, required " << options.thrust_margin_N << " N)";
  report.reason = why.str();
  report.passed = report.reason.empty();
  return report;
}

}  // namespace aerowrench::optimise
