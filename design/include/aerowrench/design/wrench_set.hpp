// Available wrench set AW = {M u | lo <= u <= hi} as half-spaces C w <= d by the hyperplane
// shifting method (Park & Kim eqs. 8-13), optionally smoothed by eq. 23.
#pragma once

#include <Eigen/Core>

namespace aerowrench {

struct HyperplaneSet {
  Eigen::MatrixXd C;          // alpha x m, unit facet normals c_j^T (eq. 10), both signs
  Eigen::VectorXd d;          // alpha, facet offsets (eq. 12)
  int subsets = 0;            // C(n, m-1) column subsets examined
  int dependent_subsets = 0;  // subsets with linearly dependent columns, skipped
  int rank = 0;               // numerical rank of M; below m the facets miss the set's flat
};

// eq. 23: (x + sqrt(x^2 + epsilon)) / 2, an over-estimate of max(0, x) by at most sqrt(epsilon)/2.
double smooth_max0(double x, double epsilon);

// Facets of the zonotope M [lo, hi] for M (m x n), 2 <= m <= 6, m <= n <= 12: for every
// (m-1)-column subset of rank m-1 the unit normals +-c of its span (eqs. 9-10) and
// d_j = sum_i lo_i p_i + max(0, (hi_i - lo_i) p_i), p_i = c_j^T m_i (eq. 12; eq. 13 when lo = 0).
// epsilon > 0 uses eq. 23 for max(0, .). A subset is dependent when its smallest singular
// value is below dependence_tolerance times its largest column norm. alpha = 2 (C(n, m-1) - dependent).
// Throws std::invalid_argument on bad sizes, lo > hi or non-finite input.
HyperplaneSet hyperplane_shifting(const Eigen::MatrixXd& M, const Eigen::VectorXd& lo,
                                  const Eigen::VectorXd& hi, double epsilon = 0.0,
                                  double dependence_tolerance = 1e-9);

// True when C w <= d + tolerance for every facet (eq. 8); false whenever rank < m (the facets of a
// flat set do not describe it).
bool contains(const HyperplaneSet& set, const Eigen::VectorXd& w, double tolerance = 0.0);

}  // namespace aerowrench
