#include "aerowrench/plant/ft_sensor.hpp"

#include "checks.hpp"

#include <cmath>

namespace aerowrench {
FtSensor::FtSensor(const FtSensorParams& params, double physics_step_s)
    : params_(params), step_s_(physics_step_s) {
  require_non_negative(params.force_sigma_N, "ft_sensor.force_sigma_N");
  require_non_negative(params.torque_sigma_Nm, "ft_sensor.torque_sigma_Nm");
  require_non_negative(params.filter_time_constant_s, "ft_sensor.filter_time_constant_s");
  require_positive(physics_step_s, "physics_step_s");
  gain_ = params.filter_time_constant_s == 0.0
              ? 1.0
              : -std::expm1(-physics_step_s / params.filter_time_constant_s);
}

void FtSensor::update(const Eigen::Vector3d& true_force_B_N,
                      const Eigen::Vector3d& true_torque_B_Nm, GaussianRandom& random,
                      double dt_s) {
  const double gain = dt_s == step_s_ || params_.filter_time_constant_s == 0.0
                          ? gain_
                          : -std::expm1(-dt_s / params_.filter_time_constant_s);
  Eigen::Vector3d force = true_force_B_N;
  Eigen::Vector3d torque = true_torque_B_Nm;
  for (int i = 0; i < 3; ++i) {
    force[i] += random.normal(params_.force_sigma_N);
  }
  for (int i = 0; i < 3; ++i) {
    torque[i] += random.normal(params_.torque_sigma_Nm);
  }
  state_.force_B_N += gain * (force - state_.force_B_N);
  state_.torque_B_Nm += gain * (torque - state_.torque_B_Nm);
}

}  // namespace aerowrench
