#include "aerowrench/design/box_lp.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace aerowrench {

BoxLpResult solve_box_lp(const Eigen::MatrixXd& M, const Eigen::VectorXd& w,
                         const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                         const Eigen::VectorXd& hi, double feasibility_tolerance) {
  const int m = static_cast<int>(M.rows()), n = static_cast<int>(M.cols());
  if (m < 1 || n < m || n > 12)
    throw std::invalid_argument("solve_box_lp: need 1 <= rows <= columns <= 12");
  if (w.size() != m || g.size() != n || lo.size() != n || hi.size() != n)
    throw std::invalid_argument("solve_box_lp: size mismatch");
  if (!M.allFinite() || !w.allFinite() || !g.allFinite() || !lo.allFinite() || !hi.allFinite())
    throw std::invalid_argument("solve_box_lp: non-finite input");
  if ((lo.array() > hi.array()).any())
    throw std::invalid_argument("solve_box_lp: lower bound above upper bound");

  // rank(M) = r < m: M u = w is U_r^T M u = U_r^T w when w is in range(M), else infeasible.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  const Eigen::VectorXd s = svd.singularValues();
  const int rank = static_cast<int>((s.array() > 1e-10 * std::max(s(0), 1e-300)).count());
  if (rank < m) {
    const Eigen::MatrixXd U = svd.matrixU().leftCols(rank);
    if ((w - U * (U.transpose() * w)).norm() > 1e-9 * std::max(1.0, w.norm())) return BoxLpResult{};
    if (rank > 0)
      return solve_box_lp(U.transpose() * M, U.transpose() * w, g, lo, hi, feasibility_tolerance);
    BoxLpResult any;  // M = 0, w = 0: each u_i at its cheaper bound
    any.feasible = true;
    any.u = (g.array() >= 0.0).select(lo, hi);
    any.cost = g.dot(any.u);
    return any;
  }

  BoxLpResult best;
  best.cost = std::numeric_limits<double>::infinity();
  std::vector<int> basis(m), nonbasic;
  for (int i = 0; i < m; ++i) basis[i] = i;
  Eigen::MatrixXd MB(m, m);
  Eigen::VectorXd u(n);
  const double scale = M.cwiseAbs().maxCoeff();
  while (true) {
    nonbasic.clear();
    for (int i = 0, b = 0; i < n; ++i) {
      if (b < m && basis[b] == i)
        ++b;
      else
        nonbasic.push_back(i);
    }
    for (int r = 0; r < m; ++r) MB.col(r) = M.col(basis[r]);
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(MB);
    const double det = std::abs(lu.determinant());
    if (det > 1e-12 * std::pow(scale, m)) {
      const int free_count = static_cast<int>(nonbasic.size());
      for (long pattern = 0; pattern < (1L << free_count); ++pattern) {
        Eigen::VectorXd rhs = w;
        for (int k = 0; k < free_count; ++k) {
          const int i = nonbasic[k];
          u(i) = (pattern >> k) & 1 ? hi(i) : lo(i);
          rhs -= M.col(i) * u(i);
        }
        const Eigen::VectorXd uB = lu.solve(rhs);
        bool inside = true;
        for (int r = 0; r < m && inside; ++r) {
          const int i = basis[r];
          inside = uB(r) >= lo(i) - feasibility_tolerance && uB(r) <= hi(i) + feasibility_tolerance;
          u(i) = std::min(std::max(uB(r), lo(i)), hi(i));
        }
        if (!inside) continue;
        const double cost = g.dot(u);
        if (cost < best.cost) {
          best.feasible = true;
          best.cost = cost;
          best.u = u;
        }
      }
    }
    int i = m - 1;
    while (i >= 0 && basis[i] == n - m + i) --i;
    if (i < 0) break;
    ++basis[i];
    for (int j = i + 1; j < m; ++j) basis[j] = basis[j - 1] + 1;
  }
  if (!best.feasible) best.cost = 0.0;
  return best;
}

}  // namespace aerowrench
