#include "aerowrench/optimise/verification.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/clp_lp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aerowrench::optimise {

double thrust_margin(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                     const Eigen::Matrix<double, 6, 1>& w) {
  const Eigen::Index n = F.cols();
  // Variables [u; t]; rows: F u = w, u_i - t >= lo_i, u_i + t <= hi_i.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 + 2 * n, n + 1);
  Eigen::VectorXd row_lo(6 + 2 * n), row_hi(6 + 2 * n);
  A.topLeftCorner(6, n) = F;
  row_lo.head(6) = w;
  row_hi.head(6) = w;
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    A(6 + i, i) = 1.0;
    A(6 + i, n) = -1.0;
    row_lo(6 + i) = lo(i);
    row_hi(6 + i) = inf;
    A(6 + n + i, i) = 1.0;
    A(6 + n + i, n) = 1.0;
    row_lo(6 + n + i) = -inf;
    row_hi(6 + n + i) = hi(i);
  }
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(n + 1);
  cost(n) = -1.0;
  const Eigen::VectorXd col_lo = Eigen::VectorXd::Constant(n + 1, -inf), col_hi = Eigen::VectorXd::Constant(n + 1, inf);
  const LpResult lp = clp_minimise(A, row_lo, row_hi, cost, col_lo, col_hi);
  return lp.optimal ? lp.x(n) : -inf;
}

VerificationReport verify_design(const Design& design, const RequiredWrenchSet& rw, const VerificationOptions& options) {
  VerificationReport report;
  const Eigen::MatrixXd F = allocation_matrix(design);
  report.rank = matrix_rank(F);
  report.cond_F = condition_number(F);
  if (report.rank < 6 || !(report.cond_F <= options.max_condition)) {
    std::ostringstream why;
    why << "rank check failed: rank " << report.rank << ", cond(F) " << report.cond_F;
    report.reason = why.str();
    return report;
  }
  const Eigen::VectorXd lo = design.thrust_min_N(), hi = design.thrust_max_N();
  report.min_thrust_margin_N = std::numeric_limits<double>::infinity();
  for (const auto& w : sample_required_set(rw, options.ball_samples)) {
    const double t = thrust_margin(F, lo, hi, w);
    ++report.points;
    if (t < -options.thrust_tolerance_N) ++report.failed_points;
    report.min_thrust_margin_N = std::min(report.min_thrust_margin_N, t);
  }
  report.passed = report.failed_points == 0;
  if (!report.passed) {
    std::ostringstream why;
    why << report.failed_points << " of " << report.points << " required wrenches are outside AW (LP thrust margin "
        << report.min_thrust_margin_N << " N)";
    report.reason = why.str();
  }
  return report;
}

}  // namespace aerowrench::optimise
