// Internal: parameter checks shared by the gain validators; messages name the parameter.
#pragma once

#include <Eigen/Core>
#include <string>

namespace aerowrench::controller {

// Every entry finite and within [lo, hi]; ControllerError "<name>[i] ..." pointing at the entry
// otherwise (`value` must be the parameter itself, not a copy).
void require_in_range(const Eigen::Ref<const Eigen::VectorXd>& value, const std::string& name,
                      double lo, double hi);
void require_finite_vector(const Eigen::Ref<const Eigen::VectorXd>& value, const std::string& name);
// validate(gains) (ControllerError naming the gain), then gains: for constructor initialisers.
template <class Gains>
const Gains& validated(const Gains& gains) {
  validate(gains);
  return gains;
}
// A restored integrator: ControllerError "<name>[i] ..." unless every |v_i| <= limit_i (what
// clamp_symmetric leaves).
void require_within_limit(const Eigen::Vector3d& v, const Eigen::Vector3d& limit,
                          const std::string& name);
// Clamp each entry of v to +-limit.
void clamp_symmetric(Eigen::Vector3d& v, const Eigen::Vector3d& limit);

}  // namespace aerowrench::controller
