// Force capabilities of a design: force efficiency (Park & Kim eq. 24) and the force reach of
// AW and its force projection AW_f (Figs. 5-7).
#pragma once

#include "aerowrench/design/design.hpp"

#include <Eigen/Core>
#include <optional>

namespace aerowrench {

struct ForceEfficiency {
  bool feasible = false;    // false when [f_d, 0] is outside AW
  double efficiency = 0.0;  // eta_f = |f_d| / sum_i u_i (eq. 24), with the optimal allocation
  Eigen::VectorXd
      thrust_N;  // argmin sum u s.t. F u = [f_d; 0], thrust limits (empty if infeasible)
};

// eta_f at body force f_d with zero torque; u is the allocation of least total thrust.
ForceEfficiency force_efficiency(const Design& design, const Eigen::Vector3d& f_d_N);

// Extent of AW_f = F_1 [u_min, u_max] along unit e: max_u e^T F_1 u = sum_i max over the bounds
// of u_i e^T v_i (the paper's AW_f numbers: +z 107.8 N, f_x -27.60 / 46.87 N in Fig. 6/7).
double force_extent(const Design& design, const Eigen::Vector3d& e);

// Largest s with s e in the set, e a unit vector: zero_torque = true uses AW and w = [s e; 0];
// false uses AW_f (any torque). Computed from the hyperplane sets (exact when F, resp. F_1,
// has full rank). nullopt when no point of the line {s e} is in the set.
std::optional<double> max_force_along(const Design& design, const Eigen::Vector3d& e,
                                      bool zero_torque);

}  // namespace aerowrench
