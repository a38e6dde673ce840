// fmi2Status names and severities of the FMI vocabulary (fmu/fmi2), in the glue's namespace.
#pragma once

#include "aerowrench/fmi2/status.hpp"

namespace aerowrench::fmu {

using fmi2::failed;
using fmi2::severity;
using fmi2::status_name;

}  // namespace aerowrench::fmu
