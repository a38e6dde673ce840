// The linear map v_i -> column i of F for fixed rotor position, spin and drag:
// a_i = M_i v_i with M_i = [I; S(r_i) + sigma_i k_i I] (Park & Kim eq. 4, Tognon eq. 8),
// obtained from the design model's allocation_column so the geometry lives in one place.
#pragma once

#include "aerowrench/design/design.hpp"

#include <Eigen/Core>
#include <vector>

namespace aerowrench::optimise {

using ColumnMap = Eigen::Matrix<double, 6, 3>;

struct RotorGeometry {
  std::vector<ColumnMap> M;  // one per rotor
  Eigen::VectorXd lo, hi;    // thrust limits, N
  int rotor_count() const { return static_cast<int>(M.size()); }
};

// From a design's rotors; their directions are ignored.
RotorGeometry rotor_geometry(const Design& design);
// F (6 x n) for stacked directions v (3n).
Eigen::MatrixXd allocation_from(const RotorGeometry& geometry, const Eigen::VectorXd& v);
// Rows 0..n+5 of every form of Problem 3: |v_i|^2 (Tognon eq. 15, = 1), then F 1 (eq. 17, = 0).
// Writes them to g and returns the largest violation.
double unit_and_balance_rows(const Eigen::VectorXd& v, const Eigen::MatrixXd& F, double* g);
// Their Jacobian over v, 3n + 18n entries in that order: the structure when `values` is null,
// else the values at v. Returns the number of entries.
int unit_and_balance_jacobian(const RotorGeometry& geometry, const double* v, int* iRow, int* jCol,
                              double* values);
// The design with directions v (normalised) and everything else from `base`.
Design with_directions(const Design& base, const Eigen::VectorXd& v);
// The design's directions stacked (3n), the inverse of with_directions.
Eigen::VectorXd stacked_directions(const Design& design);
// n directions uniformly distributed on S^2, stacked (3n).
template <class Rng>
Eigen::VectorXd random_directions(int n, Rng& rng);

}  // namespace aerowrench::optimise

#include <random>

template <class Rng>
Eigen::VectorXd aerowrench::optimise::random_directions(int n, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd v(3 * n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d x;
    do {
      // One draw per statement, z first: C++ leaves the order of constructor arguments
      // unspecified (GCC evaluates the last first, clang the first), and a seed must give the
      // same directions whichever compiler built the optimiser.
      const double z = normal(rng);
      const double y = normal(rng);
      x = Eigen::Vector3d(normal(rng), y, z);
    } while (x.norm() < 1e-6);
    v.segment<3>(3 * i) = x.normalized();
  }
  return v;
}
