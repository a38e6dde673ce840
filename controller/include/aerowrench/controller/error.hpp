// The one exception type of the controller library: bad parameters, bad sensor input, a design
// an allocator cannot serve. The message names the offending parameter or input.
#pragma once

#include <stdexcept>

namespace aerowrench::controller {

class ControllerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace aerowrench::controller
