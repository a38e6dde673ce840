// How the true body differs from the design the controller's model is built from (Tognon &
// Franchi tech. report Sec. C, parameter uncertainties): rotor directions turned off the design's,
// and the centre of mass off the design's centre, where the controller puts it.
#pragma once

#include "aerowrench/design/design.hpp"

#include <Eigen/Core>
#include <cstdint>

namespace aerowrench {

// The design with every rotor's direction v_i turned by angle_rad about a unit axis a_i ⊥ v_i,
// v_i' = cos(angle) v_i + sin(angle) (a_i × v_i); a_i is a Gaussian vector drawn from `seed`
// (one stream of its own), projected onto the plane ⊥ v_i.
Design with_direction_errors(const Design& design, double angle_rad, std::uint64_t seed);

// The map of a wrench about the design's centre to the same forces' wrench about a point c_B
// (body frame) from it: [f; tau] -> [f; tau - c_B x f].
Eigen::Matrix<double, 6, 6> wrench_about(const Eigen::Vector3d& c_B);

}  // namespace aerowrench
