// The full allocation matrix F(design) and its structural properties.
// F = [F_1; F_2], column i = [v_i ; r_i x v_i + sigma_i k_i v_i]
// (Park & Kim eqs. 2-4, Tognon & Franchi eqs. 1-3). w = F u with u the rotor thrusts in N.
#pragma once

#include "aerowrench/design/design.hpp"

#include <Eigen/Core>

namespace aerowrench {

// 6 x n with n <= kMaxRotors, fixed-capacity storage: no heap allocation.
using AllocationMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRotors>;
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;
using Wrench = Eigen::Matrix<double, 6, 1>;

// Column i of F for one rotor (the only place the geometry is turned into a wrench).
Wrench allocation_column(const Rotor& rotor);
// The full allocation matrix of a design.
AllocationMatrix allocation_matrix(const Design& design);

// Numerical rank by SVD: singular values above tol * sigma_max.
int matrix_rank(const Eigen::MatrixXd& F, double relative_tolerance = 1e-9);
// sigma_max / sigma_min over the 6 singular values; +inf when matrix_rank(F) < 6.
double condition_number(const Eigen::MatrixXd& F);
// Orthonormal basis of null(F) (n x (n - rank)).
Eigen::MatrixXd null_space(const Eigen::MatrixXd& F, double relative_tolerance = 1e-9);
// Balanced design (Tognon Def. 4): ||F 1|| <= tolerance.
bool is_balanced(const Eigen::MatrixXd& F, double tolerance = 1e-9);

struct OmniplusReport {
  bool omniplus = false;  // rank 6 and a strictly positive null vector (Tognon Prop. 1, Cor. 2)
  int rank = 0;
  Eigen::VectorXd null_vector;  // b > 0 with F b = 0, max-normalised to 1; empty if none
  double min_entry = 0.0;       // min_i b_i of the best null vector found (LP margin)
  std::string reason;           // why not, when omniplus is false
};
// Omniplus test: rank(F) = 6 and max_{b in null(F), |b|_inf <= 1} min_i b_i > 0, solved as an LP.
OmniplusReport check_omniplus(const Eigen::MatrixXd& F);

}  // namespace aerowrench
