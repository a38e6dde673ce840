// The one exception type of the controller library: bad parameters, bad sensor input, a design
// an allocator cannot serve. The message names the offending parameter or input.
#pragma once

#include <stdexcept>

#include "aerowrench/design/parameter_error.hpp"

namespace aerowrench::controller {

// A parameter check also says which value failed (parameter_error.hpp).
class ControllerError : public ParameterError<std::invalid_argument> {
 public:
  using ParameterError::ParameterError;
};

}  // namespace aerowrench::controller
