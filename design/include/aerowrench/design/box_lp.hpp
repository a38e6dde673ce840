// Small linear programs over the rotor box, solved exactly by basis enumeration (no LP library):
// min g^T u  s.t.  M u = w,  lo <= u <= hi, with M m x n and n <= 12. A rank-deficient M is
// reduced to its row space first (a flat multirotor's F has rank 4).
// An optimum is attained at a vertex: n - m entries at a bound and the m basic entries solving
// M_B u_B = w - M_N u_N. Cost: C(n, m) bases x 2^(n-m) bound patterns (n = 12, m = 6: 59136).
#pragma once

#include <Eigen/Core>

namespace aerowrench {

struct BoxLpResult {
  bool feasible = false;
  double cost = 0.0;
  Eigen::VectorXd u;  // empty when infeasible
};

// `feasibility_tolerance` is the allowed bound violation of the basic entries (same unit as u).
// Throws std::invalid_argument on bad sizes, n > 12 or lo > hi.
BoxLpResult solve_box_lp(const Eigen::MatrixXd& M, const Eigen::VectorXd& w,
                         const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                         const Eigen::VectorXd& hi, double feasibility_tolerance = 1e-9);

}  // namespace aerowrench
