// fmi2Status: its names and its ranking by severity (FMI 2.0 Sec. 2.1.3):
// OK < Warning < Discard < Error < Fatal.
#pragma once

#include "fmi2FunctionTypes.h"

namespace aerowrench::fmi2 {

constexpr int severity(fmi2Status s) {
  // fmi2Pending is not an outcome of a finished call; rank it with Warning.
  return s == fmi2Pending ? 1 : static_cast<int>(s);
}

// An error or a fatal error: the instance leaves its state for Error or Fatal.
constexpr bool failed(fmi2Status s) { return severity(s) >= severity(fmi2Error); }

constexpr const char* status_name(fmi2Status s) {
  switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
  }
  return "unknown status";
}

}  // namespace aerowrench::fmi2
