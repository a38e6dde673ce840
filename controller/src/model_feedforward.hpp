// Internal: the model-inversion terms both wrench controllers share (Tognon eq. 18, Park & Kim
// eq. 27), with the desired attitude seen from the measured body R:
//   omega_d  = R^T R_d omega_d^ref                    desired angular velocity, body axes
//   alpha_ff = R^T R_d alpha_d^ref - omega x omega_d  (= d/dt omega_d)
//   force_W  = m (a_d + g e3)                         realises a_d against gravity, world axes
//   torque_B = J alpha_ff + omega x J omega           realises alpha_ff, body axes
#pragma once

#include "aerowrench/controller/reference.hpp"
#include "aerowrench/controller/vehicle_state.hpp"

#include <Eigen/Core>

namespace aerowrench::controller {

struct ModelFeedforward {
  Eigen::Matrix3d R_d;        // desired body-to-world rotation
  Eigen::Vector3d omega_d_B;  // omega_d above
  Eigen::Vector3d force_W;
  Eigen::Vector3d torque_B;
};

ModelFeedforward model_feedforward(double mass_kg, double gravity_mps2,
                                   const Eigen::Matrix3d& inertia_B, const Reference& ref,
                                   const VehicleState& x);

}  // namespace aerowrench::controller
