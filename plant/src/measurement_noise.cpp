#include "aerowrench/plant/measurement_noise.hpp"

#include "checks.hpp"

#include <cmath>

namespace aerowrench {
namespace {

void add_noise(Eigen::Vector3d& x, double sigma, GaussianRandom& random) {
  if (sigma > 0.0) {
    for (int i = 0; i < 3; ++i) {
      x[i] += random.normal(sigma);
    }
  }
}

}  // namespace

MeasurementNoise::MeasurementNoise(const NoiseParams& params) : params_(params) {
  require_non_negative(params.position_sigma_m, "noise.position_sigma_m");
  require_non_negative(params.velocity_sigma_mps, "noise.velocity_sigma_mps");
  require_non_negative(params.attitude_sigma_rad, "noise.attitude_sigma_rad");
  require_non_negative(params.angular_velocity_sigma_radps, "noise.angular_velocity_sigma_radps");
}

RigidBodyState MeasurementNoise::measure(const RigidBodyState& truth,
                                         GaussianRandom& random) const {
  RigidBodyState measured = truth;
  add_noise(measured.p_W, params_.position_sigma_m, random);
  add_noise(measured.v_W, params_.velocity_sigma_mps, random);
  if (params_.attitude_sigma_rad > 0.0) {
    Eigen::Vector3d delta_B = Eigen::Vector3d::Zero();
    add_noise(delta_B, params_.attitude_sigma_rad, random);
    const double angle = delta_B.norm();
    const Eigen::Quaterniond dq =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, delta_B / angle))
                    : Eigen::Quaterniond::Identity();
    measured.q_WB = (truth.q_WB * dq).normalized();
  }
  add_noise(measured.omega_B, params_.angular_velocity_sigma_radps, random);
  return measured;
}

}  // namespace aerowrench
