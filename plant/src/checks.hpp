// Parameter checks shared by the plant's parts; each throws PlantError naming the parameter and
// pointing at the checked value (so `value` is the parameter itself, not a copy).
#pragma once

#include "aerowrench/plant/plant_params.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace aerowrench {

// Shortest text that reads back to the same double.
inline std::string number_text(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

inline void require_positive(const double& value, const std::string& name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw PlantError(name, " = " + number_text(value) + " must be finite and positive", &value);
  }
}

inline void require_non_negative(const double& value, const std::string& name) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw PlantError(name, " = " + number_text(value) + " must be finite and >= 0", &value);
  }
}

inline void require_finite(const double& value, const std::string& name) {
  if (!std::isfinite(value)) throw PlantError(name, " must be finite", &value);
}

// Points at the first entry that is not finite.
inline void require_finite(const Eigen::Ref<const Eigen::VectorXd>& value,
                           const std::string& name) {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i])) throw PlantError(name, " must be finite", value.data() + i);
  }
}

}  // namespace aerowrench
