#include "aerowrench/plant/model_errors.hpp"

#include "aerowrench/plant/random.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace aerowrench {

namespace {

// Keeps the direction errors' draws apart from the measurement noise drawn from the same seed.
constexpr std::uint64_t kDirectionStream = 0x9E3779B97F4A7C15ULL;

}  // namespace

Design with_direction_errors(const Design& design, double angle_rad, std::uint64_t seed) {
  Design out = design;
  if (angle_rad == 0.0) return out;
  GaussianRandom random(seed ^ kDirectionStream);
  for (Rotor& rotor : out.rotors) {
    const Eigen::Vector3d v = rotor.direction_B.normalized();
    Eigen::Vector3d axis;
    do {
      const Eigen::Vector3d g(random.normal(), random.normal(), random.normal());
      axis = g - g.dot(v) * v;
    } while (axis.norm() < 1e-6);
    axis.normalize();
    rotor.direction_B = std::cos(angle_rad) * v + std::sin(angle_rad) * axis.cross(v);
  }
  return out;
}

Eigen::Matrix<double, 6, 6> wrench_about(const Eigen::Vector3d& c_B) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  A.block<3, 3>(3, 0) << 0.0, c_B.z(), -c_B.y(), -c_B.z(), 0.0, c_B.x(), c_B.y(), -c_B.x(), 0.0;
  return A;
}

}  // namespace aerowrench
