// Containment margins computed by hand, independent of hyperplane shifting (wrench_set.hpp).
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/required_wrench.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

// The exact containment margin of RW_total in AW for n = 6, by hand: AW = F [lo, hi] is a
// parallelepiped whose facets are the rows r_i of F^-1 (lo_i <= r_i w <= hi_i); the distance of
// facet i beyond RW_total is (hi_i - max r_i w) / |r_i| and (min r_i w - lo_i) / |r_i|, with the
// ball's extremes r_i w_hover +- F_h |r_i,force|. Independent of hyperplane shifting.
inline double parallelepiped_containment_margin(const aerowrench::Design& d,
                                                const aerowrench::RequiredWrenchSet& rw) {
  const Eigen::MatrixXd R = aerowrench::allocation_matrix(d).inverse();
  double margin = INFINITY;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix<double, 1, 6> r = R.row(i);
    double top = r.dot(rw.hover) + rw.ball_radius_N * r.head<3>().norm();
    double bottom = r.dot(rw.hover) - rw.ball_radius_N * r.head<3>().norm();
    for (const auto& w : rw.contacts) {
      top = std::max(top, r.dot(w));
      bottom = std::min(bottom, r.dot(w));
    }
    margin = std::min({margin, (d.rotors[i].thrust_max_N - top) / r.norm(),
                       (bottom - d.rotors[i].thrust_min_N) / r.norm()});
  }
  return margin;
}
