// A start value or parameter (SSD binding, --set) checked against the model description
// and set before initialisation (FMI 2.0 Sec. 2.2.7).
#pragma once

#include "fmu.hpp"
#include "model_description.hpp"

#include <string>

namespace aerowrench::cosim {

struct StartValue {
  size_t component = 0;  // index of the component (set by the caller)
  fmi2ValueReference vr = 0;
  VarType type = VarType::Real;
  double number = 0.0;  // Real, Integer, Enumeration, Boolean (0/1)
  std::string text;     // String
};

// Parses `text` as the type of `variable` (Booleans: true/false/1/0). Throws
// std::invalid_argument naming `origin`, the variable and the cause: no such variable, not
// settable before initialisation, or not a valid value (non-finite Reals rejected).
StartValue parse_start_value(const ModelDescription& model, const std::string& component,
                             const std::string& variable, const std::string& text,
                             const std::string& origin);

void apply_start_value(FmuInstance& instance, const StartValue& value);

}  // namespace aerowrench::cosim
