// Omniplus test (Tognon & Franchi Prop. 1 / Cor. 2): rank(F) = 6 and some b > 0 with F b = 0.
// With N an orthonormal basis of null(F), b = N y; the LP
//   max t  s.t.  N y >= t 1,  N y <= 1,  t >= 0
// has t* > 0 exactly when a strictly positive null vector exists. y = y+ - y- makes every
// variable non-negative and the origin feasible, so a plain simplex with Bland's rule solves it.
#include "aerowrench/design/allocation_matrix.hpp"

#include <cmath>

namespace aerowrench {
namespace {

// max c^T x s.t. A x <= b, x >= 0, with b >= 0. Returns x (dense tableau, Bland's rule).
Eigen::VectorXd simplex_origin_feasible(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                        const Eigen::VectorXd& c) {
  const Eigen::Index m = A.rows(), nv = A.cols();
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m + 1, nv + m + 1);
  T.topLeftCorner(m, nv) = A;
  T.block(0, nv, m, m).setIdentity();
  T.topRightCorner(m, 1) = b;
  T.bottomLeftCorner(1, nv) = -c.transpose();
  std::vector<Eigen::Index> basis(m);
  for (Eigen::Index i = 0; i < m; ++i) basis[i] = nv + i;
  constexpr double eps = 1e-12;
  for (int iteration = 0; iteration < 10000; ++iteration) {
    Eigen::Index entering = -1;
    for (Eigen::Index j = 0; j < nv + m; ++j)
      if (T(m, j) < -eps) {
        entering = j;
        break;
      }
    if (entering < 0) break;
    Eigen::Index leaving = -1;
    double best = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (T(i, entering) <= eps) continue;
      const double ratio = T(i, nv + m) / T(i, entering);
      if (leaving < 0 || ratio < best - eps ||
          (std::abs(ratio - best) <= eps && basis[i] < basis[leaving])) {
        leaving = i;
        best = ratio;
      }
    }
    if (leaving < 0) break;  // unbounded direction; cannot happen here since t <= 1
    T.row(leaving) /= T(leaving, entering);
    for (Eigen::Index i = 0; i <= m; ++i)
      if (i != leaving) T.row(i) -= T(i, entering) * T.row(leaving);
    basis[leaving] = entering;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nv);
  for (Eigen::Index i = 0; i < m; ++i)
    if (basis[i] < nv) x[basis[i]] = T(i, nv + m);
  return x;
}

}  // namespace

OmniplusReport check_omniplus(const Eigen::MatrixXd& F) {
  OmniplusReport report;
  report.rank = matrix_rank(F);
  const Eigen::MatrixXd N = null_space(F);
  const Eigen::Index n = F.cols(), k = N.cols();
  if (k == 0) {
    report.reason = "null(F) is {0}: no positive null vector (Cor. 2 needs n >= 7)";
    return report;
  }
  // Variables [y+ (k), y- (k), t]; rows: t - N y <= 0 and N y <= 1.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * k + 1);
  A.block(0, 0, n, k) = -N;
  A.block(0, k, n, k) = N;
  A.col(2 * k).head(n).setOnes();
  A.block(n, 0, n, k) = N;
  A.block(n, k, n, k) = -N;
  Eigen::VectorXd b(2 * n);
  b << Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2 * k + 1);
  c[2 * k] = 1.0;
  const Eigen::VectorXd x = simplex_origin_feasible(A, b, c);
  const Eigen::VectorXd y = x.head(k) - x.segment(k, k);
  const Eigen::VectorXd null_vector = N * y;
  report.min_entry = null_vector.minCoeff();
  if (report.min_entry > 1e-9) report.null_vector = null_vector / null_vector.maxCoeff();
  if (report.rank != 6) {
    report.reason = "rank(F) = " + std::to_string(report.rank) + " < 6";
  } else if (report.min_entry <= 1e-9) {
    report.reason = "no strictly positive vector in null(F)";
  } else {
    report.omniplus = true;
  }
  return report;
}

}  // namespace aerowrench
