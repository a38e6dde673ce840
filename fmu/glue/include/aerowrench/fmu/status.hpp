// Statuses ranked by severity (FMI 2.0 Sec. 2.1.3): OK < Warning < Discard < Error < Fatal.
#pragma once

#include "fmi2FunctionTypes.h"

namespace aerowrench::fmu {

constexpr int severity(fmi2Status s) {
  // fmi2Pending is not an outcome of a finished call; rank it with Warning.
  return s == fmi2Pending ? 1 : static_cast<int>(s);
}

// An error or a fatal error: the instance leaves its state for Error or Fatal.
constexpr bool failed(fmi2Status s) { return severity(s) >= severity(fmi2Error); }

const char* status_name(fmi2Status s);

}  // namespace aerowrench::fmu
