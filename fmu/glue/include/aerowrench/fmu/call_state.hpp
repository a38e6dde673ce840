// The co-simulation call-sequence state machine of the FMI vocabulary (fmu/fmi2), in the
// glue's namespace.
#pragma once

#include "aerowrench/fmi2/call_state.hpp"

namespace aerowrench::fmu {

using fmi2::allowed;
using fmi2::Call;
using fmi2::CallState;
using fmi2::settable;
using fmi2::state_name;

}  // namespace aerowrench::fmu
