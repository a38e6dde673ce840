#include "aerowrench/optimise/rotor_geometry.hpp"

#include "aerowrench/design/allocation_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::optimise {

RotorGeometry rotor_geometry(const Design& design) {
  RotorGeometry geometry;
  geometry.lo = design.thrust_min_N();
  geometry.hi = design.thrust_max_N();
  for (const Rotor& rotor : design.rotors) {
    ColumnMap M;
    for (int axis = 0; axis < 3; ++axis) {
      Rotor unit = rotor;
      unit.direction_B = Eigen::Vector3d::Unit(axis);
      M.col(axis) = allocation_column(unit);
    }
    geometry.M.push_back(M);
  }
  return geometry;
}

Eigen::MatrixXd allocation_from(const RotorGeometry& geometry, const Eigen::VectorXd& v) {
  const int n = geometry.rotor_count();
  if (v.size() != 3 * n) throw std::invalid_argument("allocation_from: need 3 n direction entries");
  Eigen::MatrixXd F(6, n);
  for (int i = 0; i < n; ++i)
    F.col(i) = geometry.M[static_cast<std::size_t>(i)] * v.segment<3>(3 * i);
  return F;
}

double unit_and_balance_rows(const Eigen::VectorXd& v, const Eigen::MatrixXd& F, double* g) {
  const int n = static_cast<int>(F.cols());
  double violation = 0.0;
  for (int i = 0; i < n; ++i) {
    g[i] = v.segment<3>(3 * i).squaredNorm();
    violation = std::max(violation, std::abs(g[i] - 1.0));
  }
  const Eigen::VectorXd balance = F.rowwise().sum();
  for (int k = 0; k < 6; ++k) {
    g[n + k] = balance(k);
    violation = std::max(violation, std::abs(balance(k)));
  }
  return violation;
}

int unit_and_balance_jacobian(const RotorGeometry& geometry, const double* v, int* iRow, int* jCol,
                              double* values) {
  const int n = geometry.rotor_count();
  int e = 0;
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a, ++e) {
      if (values == nullptr) {
        iRow[e] = i;
        jCol[e] = 3 * i + a;
      } else {
        values[e] = 2.0 * v[3 * i + a];
      }
    }
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a, ++e) {
        if (values == nullptr) {
          iRow[e] = n + k;
          jCol[e] = 3 * i + a;
        } else {
          values[e] = geometry.M[static_cast<std::size_t>(i)](k, a);
        }
      }
  return e;
}

Design with_directions(const Design& base, const Eigen::VectorXd& v) {
  if (v.size() != 3 * base.rotor_count())
    throw std::invalid_argument("with_directions: need 3 n direction entries");
  Design design = base;
  for (int i = 0; i < base.rotor_count(); ++i)
    design.rotors[static_cast<std::size_t>(i)].direction_B = v.segment<3>(3 * i).normalized();
  return design;
}

Eigen::VectorXd stacked_directions(const Design& design) {
  Eigen::VectorXd v(3 * design.rotor_count());
  for (int i = 0; i < design.rotor_count(); ++i)
    v.segment<3>(3 * i) = design.rotors[static_cast<std::size_t>(i)].direction_B;
  return v;
}

}  // namespace aerowrench::optimise
