// Measured state = true state + Gaussian noise per channel (Tognon tech. report Sec. B):
// p and v additive in the world frame, omega additive in the body frame, attitude
// q_meas = q_true * exp(delta/2) with delta ~ N(0, sigma_R^2 I) a body-frame rotation vector.
// Zero sigma gives the true value exactly and draws no sample.
#pragma once

#include "aerowrench/plant/plant_params.hpp"
#include "aerowrench/plant/random.hpp"
#include "aerowrench/plant/rigid_body_state.hpp"

namespace aerowrench {

class MeasurementNoise {
 public:
  explicit MeasurementNoise(const NoiseParams& params);  // throws PlantError for sigma < 0
  RigidBodyState measure(const RigidBodyState& truth, GaussianRandom& random) const;

 private:
  NoiseParams params_;
};

}  // namespace aerowrench
