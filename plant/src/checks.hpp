// Parameter checks shared by the plant's parts; each throws PlantError naming the parameter.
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

inline void require_positive(double value, const std::string& name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw PlantError(name + " = " + number_text(value) + " must be finite and positive");
  }
}

inline void require_non_negative(double value, const std::string& name) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw PlantError(name + " = " + number_text(value) + " must be finite and >= 0");
  }
}

inline void require_finite(const Eigen::Ref<const Eigen::VectorXd>& value, const std::string& name) {
  if (!value.allFinite()) {
    throw PlantError(name + " must be finite");
  }
}

}  // namespace aerowrench
