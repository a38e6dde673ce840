// Required wrench sets of Park & Kim Sec. III-A at R_B = I and their containment in AW.
#pragma once

#include "aerowrench/design/wrench_set.hpp"

#include <Eigen/Core>
#include <vector>

namespace aerowrench {

// RW_total = hull( RW_hover (+) RW_h , RW_contact points ): a force ball of radius
// ball_radius_N around the hover wrench with zero torque (eqs. 15-19) and contact wrenches (eq. 20).
struct RequiredWrenchSet {
  Eigen::Matrix<double, 6, 1> hover =
      Eigen::Matrix<double, 6, 1>::Zero();            // [0,0,mg,0,0,0] (eq. 15)
  double ball_radius_N = 0.0;                         // F_h (eq. 16)
  std::vector<Eigen::Matrix<double, 6, 1>> contacts;  // eq. 20 points
};

// Park & Kim's task: hover [0,0,mg], ball F_h, one contact [F_c e_c, mg] with zero torque.
// Throws std::invalid_argument for a non-positive m g, negative F_h or F_c, or a zero e_c.
RequiredWrenchSet park_kim_required_set(
    double mass_kg, double gravity_mps2, double ball_radius_N, double contact_force_N,
    const Eigen::Vector3d& contact_direction = Eigen::Vector3d::UnitX());

// Support function max_{w in RW_total} c^T w = max(c^T w_hover + F_h |c_f|, max_k c^T w_contact,k)
// (eq. 37 for the ball; the hull's support is the max over its parts).
double support(const RequiredWrenchSet& rw, const Eigen::Matrix<double, 6, 1>& c);

// min_j (d_j - max_{w in RW_total} c_j^T w): >= 0 exactly when RW_total is inside AW.
// Returns -inf when F has rank < 6 (degenerate facets would otherwise report a false containment).
double containment_margin(const HyperplaneSet& aw, const RequiredWrenchSet& rw);

// Verification points of RW_total: hover, every contact, and `ball_samples` points on the
// F_h sphere around hover (Fibonacci lattice, deterministic).
std::vector<Eigen::Matrix<double, 6, 1>> sample_required_set(const RequiredWrenchSet& rw,
                                                             int ball_samples);

}  // namespace aerowrench
