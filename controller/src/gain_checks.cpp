#include "gain_checks.hpp"

#include "aerowrench/controller/error.hpp"

#include <cmath>
#include <limits>

namespace aerowrench::controller {

void require_in_range(const Eigen::Ref<const Eigen::VectorXd>& value, const std::string& name,
                      double lo, double hi) {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    const double x = value[i];
    if (!std::isfinite(x) || x < lo || x > hi) {
      std::string range = "[" + std::to_string(lo) + ", " +
                          (std::isinf(hi) ? std::string("inf") : std::to_string(hi)) + "]";
      throw ControllerError(name + "[" + std::to_string(i) + "]",
                            " = " + std::to_string(x) + " must be finite and in " + range,
                            value.data() + i);
    }
  }
}

void require_finite_vector(const Eigen::Ref<const Eigen::VectorXd>& value,
                           const std::string& name) {
  require_in_range(value, name, -std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::max());
}

void require_within_limit(const Eigen::Vector3d& v, const Eigen::Vector3d& limit,
                          const std::string& name) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (!(std::abs(v[i]) <= limit[i])) {
      throw ControllerError(name + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) +
                            " is outside its anti-windup limit +-" + std::to_string(limit[i]));
    }
  }
}

void clamp_symmetric(Eigen::Vector3d& v, const Eigen::Vector3d& limit) {
  v = v.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace aerowrench::controller
