// The rules a design must satisfy (ARCHITECTURE.md "The design file").
#include "aerowrench/design/design.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace aerowrench {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw DesignError(source + ": " + key + ": " + what);
}

void require_finite(double x, const std::string& source, const std::string& key) {
  if (!std::isfinite(x)) fail(source, key, "must be finite");
}

}  // namespace

void validate_design(const Design& design, const std::string& source) {
  require_finite(design.mass_kg, source, "mass");
  if (!(design.mass_kg > 0.0)) fail(source, "mass", "must be positive");
  require_finite(design.gravity_mps2, source, "gravity");
  if (!(design.gravity_mps2 > 0.0)) fail(source, "gravity", "must be positive");

  const Eigen::Matrix3d& J = design.inertia_B_kgm2;
  if (!J.allFinite()) fail(source, "inertia", "must be finite");
  const double scale = J.cwiseAbs().maxCoeff();
  if (!((J - J.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * std::max(scale, 1e-300)))
    fail(source, "inertia", "must be symmetric");
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .minCoeff();
  if (!(smallest > 0.0)) fail(source, "inertia", "must be positive definite");

  const int n = design.rotor_count();
  if (n < 1 || n > kMaxRotors)
    fail(source, "rotors",
         "has " + std::to_string(n) + " rotors, expected 1.." + std::to_string(kMaxRotors));
  for (int i = 0; i < n; ++i) {
    const Rotor& r = design.rotors[i];
    const std::string key = "rotors[" + std::to_string(i) + "]";
    if (!r.position_B_m.allFinite()) fail(source, key + ".position", "must be finite");
    if (!r.direction_B.allFinite()) fail(source, key + ".direction", "must be finite");
    if (!(std::abs(r.direction_B.norm() - 1.0) <= 1e-9))
      fail(source, key + ".direction", "must be a unit vector (zero length cannot be normalised)");
    if (r.spin != 1 && r.spin != -1)
      fail(source, key + ".spin", "must be -1 or +1, got " + std::to_string(r.spin));
    require_finite(r.drag_ratio_m, source, key + ".drag_ratio");
    if (!(r.drag_ratio_m >= 0.0)) fail(source, key + ".drag_ratio", "must not be negative");
    require_finite(r.thrust_min_N, source, key + ".thrust_min");
    require_finite(r.thrust_max_N, source, key + ".thrust_max");
    if (!(r.thrust_min_N >= 0.0)) fail(source, key + ".thrust_min", "must not be negative");
    if (!(r.thrust_min_N < r.thrust_max_N))
      fail(source, key + ".thrust_min", "must be below thrust_max");
    require_finite(r.thrust_coefficient, source, key + ".thrust_coefficient");
    if (!(r.thrust_coefficient > 0.0))
      fail(source, key + ".thrust_coefficient", "must be positive");
  }
  if (design.hover_thrust_N.size() != 0) {
    if (design.hover_thrust_N.size() != n)
      fail(source, "hover_thrust", "must have one entry per rotor");
    if (!design.hover_thrust_N.allFinite()) fail(source, "hover_thrust", "must be finite");
    for (int i = 0; i < n; ++i) {
      const Rotor& r = design.rotors[i];
      const double slack = 1e-9 * r.thrust_max_N;
      if (design.hover_thrust_N[i] < r.thrust_min_N - slack ||
          design.hover_thrust_N[i] > r.thrust_max_N + slack)
        fail(source, "hover_thrust[" + std::to_string(i) + "]",
             "lies outside [thrust_min, thrust_max]");
    }
  }
}

}  // namespace aerowrench
