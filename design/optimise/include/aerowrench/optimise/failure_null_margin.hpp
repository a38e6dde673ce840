// How far the rotors left after a single failure are from losing omniplus: Tognon & Franchi
// Prop. 1 asks for a strictly positive null vector of their F; its least entry, at the null vector
// of mean 1 that makes it largest, is the margin.
#pragma once

#include "aerowrench/optimise/rotor_geometry.hpp"

#include <cmath>
#include <vector>

namespace aerowrench::optimise {

struct FailureNullMargin {
  // max s over y with F y = 0, y_r = 0, sum_i y_i = n - 1, y_i >= s (i != r): an LP (Clp). > 0
  // exactly when the rotors other than r are omniplus; -inf when no such y exists (rank 6 with
  // n - 1 = 6 rotors, say).
  double margin = -INFINITY;
  Eigen::VectorXd y;  // the maximiser (n entries, y_r = 0); empty when margin is -inf
};

// For stacked directions v (3n) and the failed rotor r (0-based).
FailureNullMargin failure_null_margin(const RotorGeometry& geometry, const Eigen::VectorXd& v,
                                      int r);

// Whether every rotor of `tolerated` (0-based) has failure_null_margin >= margin - tolerance.
bool keeps_tolerated_failures(const RotorGeometry& geometry, const Eigen::VectorXd& v,
                              const std::vector<int>& tolerated, double margin, double tolerance);

}  // namespace aerowrench::optimise
