// Force/torque sensor at the tool bar root: raw = true + N(0, sigma^2) per axis each physics
// step, then y += (1 - exp(-h / tau)) (raw - y) (exact first-order filter; tau = 0: y = raw).
#pragma once

#include "aerowrench/plant/plant_params.hpp"
#include "aerowrench/plant/random.hpp"

#include <Eigen/Core>

namespace aerowrench {

struct FtSensorState {
  Eigen::Vector3d force_B_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();
};

class FtSensor {
 public:
  FtSensor(const FtSensorParams& params, double physics_step_s);  // throws PlantError
  void update(const Eigen::Vector3d& true_force_B_N, const Eigen::Vector3d& true_torque_B_Nm,
              GaussianRandom& random) {
    update(true_force_B_N, true_torque_B_Nm, random, step_s_);
  }
  // The same over a part dt_s of a physics step (the filter gain is that of dt_s).
  void update(const Eigen::Vector3d& true_force_B_N, const Eigen::Vector3d& true_torque_B_Nm,
              GaussianRandom& random, double dt_s);
  const Eigen::Vector3d& force_B_N() const { return state_.force_B_N; }
  const Eigen::Vector3d& torque_B_Nm() const { return state_.torque_B_Nm; }
  const FtSensorState& state() const { return state_; }
  void set_state(const FtSensorState& state) { state_ = state; }

 private:
  FtSensorParams params_;
  double step_s_;
  double gain_;
  FtSensorState state_;
};

}  // namespace aerowrench
