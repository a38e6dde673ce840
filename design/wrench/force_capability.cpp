#include "aerowrench/design/force_efficiency.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/box_lp.hpp"
#include "aerowrench/design/wrench_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aerowrench {

namespace {

Eigen::Vector3d unit(const Eigen::Vector3d& e, const char* who) {
  if (!e.allFinite() || !(e.norm() > 0.0))
    throw std::invalid_argument(std::string(who) + ": direction must be non-zero and finite");
  return e.normalized();
}

}  // namespace

ForceEfficiency force_efficiency(const Design& design, const Eigen::Vector3d& f_d_N) {
  if (!f_d_N.allFinite()) throw std::invalid_argument("force_efficiency: non-finite desired force");
  const Eigen::MatrixXd F = allocation_matrix(design);
  Wrench w = Wrench::Zero();
  w.head<3>() = f_d_N;
  const BoxLpResult lp = solve_box_lp(F, w, Eigen::VectorXd::Ones(F.cols()), design.thrust_min_N(),
                                      design.thrust_max_N());
  ForceEfficiency result;
  if (!lp.feasible || !(lp.cost > 0.0)) return result;
  result.feasible = true;
  result.efficiency = f_d_N.norm() / lp.cost;
  result.thrust_N = lp.u;
  return result;
}

double force_extent(const Design& design, const Eigen::Vector3d& e) {
  const Eigen::Vector3d n = unit(e, "force_extent");
  double extent = 0.0;
  for (const Rotor& rotor : design.rotors) {
    const double p = n.dot(rotor.direction_B);
    extent += std::max(rotor.thrust_min_N * p, rotor.thrust_max_N * p);
  }
  return extent;
}

std::optional<double> max_force_along(const Design& design, const Eigen::Vector3d& e,
                                      bool zero_torque) {
  const Eigen::Vector3d n = unit(e, "max_force_along");
  const Eigen::MatrixXd F = allocation_matrix(design);
  const Eigen::MatrixXd M = zero_torque ? F : Eigen::MatrixXd(F.topRows(3));
  const HyperplaneSet set = hyperplane_shifting(M, design.thrust_min_N(), design.thrust_max_N());
  Eigen::VectorXd ray = Eigen::VectorXd::Zero(M.rows());
  ray.head<3>() = n;
  double upper = std::numeric_limits<double>::infinity(), lower = -upper;
  const double tol = 1e-12;
  for (Eigen::Index j = 0; j < set.C.rows(); ++j) {
    const double a = set.C.row(j).dot(ray);
    if (a > tol)
      upper = std::min(upper, set.d(j) / a);
    else if (a < -tol)
      lower = std::max(lower, set.d(j) / a);
    else if (set.d(j) < -1e-9)
      return std::nullopt;
  }
  if (set.C.rows() == 0 || lower > upper + 1e-9 || !std::isfinite(upper)) return std::nullopt;
  return upper;
}

}  // namespace aerowrench
