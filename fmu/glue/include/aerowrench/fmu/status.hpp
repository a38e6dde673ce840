// A status that only grows in severity (FMI 2.0 Sec. 2.1.3): OK < Warning < Discard < Error < Fatal.
#pragma once

#include "fmi2FunctionTypes.h"

namespace aerowrench::fmu {

constexpr int severity(fmi2Status s) {
  // fmi2Pending is not an outcome of a finished call; rank it with Warning.
  return s == fmi2Pending ? 1 : static_cast<int>(s);
}

class Status {
 public:
  void raise(fmi2Status s) {
    if (severity(s) > severity(value_)) value_ = s;
  }
  fmi2Status value() const { return value_; }
  bool failed() const { return severity(value_) >= severity(fmi2Error); }

 private:
  fmi2Status value_ = fmi2OK;
};

const char* status_name(fmi2Status s);

}  // namespace aerowrench::fmu
