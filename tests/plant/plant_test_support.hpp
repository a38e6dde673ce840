// Shared helpers of the plant tests: the reference designs and an exact hover thrust.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"
#include "reference_designs.hpp"

#include <Eigen/Dense>
#include <string>

namespace aerowrench::test {

// The design's printed hover thrust corrected by least squares so that F u = [0, 0, m g, 0, 0, 0]
// to rounding (the files print 4 decimals, which would leave a 1e-4 N residual force).
inline RotorVector exact_hover_thrust(const Design& design) {
  const Eigen::MatrixXd F = allocation_matrix(design);
  const Eigen::VectorXd w = design.hover_wrench_B();
  Eigen::VectorXd u = design.hover_thrust_N;
  for (int pass = 0; pass < 3; ++pass) {
    u += F.completeOrthogonalDecomposition().solve(w - F * u);
  }
  return u;
}

// Column i of F written out from the rotor's fields (ARCHITECTURE.md): [v; r x v + sigma k v].
inline Eigen::Matrix<double, 6, 1> hand_column(const Rotor& rotor) {
  const Eigen::Vector3d v = rotor.direction_B.normalized();
  Eigen::Matrix<double, 6, 1> column;
  column << v, rotor.position_B_m.cross(v) + rotor.spin * rotor.drag_ratio_m * v;
  return column;
}

}  // namespace aerowrench::test
