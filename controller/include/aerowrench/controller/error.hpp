// The one exception type of the controller library: bad parameters, bad sensor input, a design
// an allocator cannot serve. The message names the offending parameter or input.
#pragma once

#include <stdexcept>
#include <string>

namespace aerowrench::controller {

// A parameter check also says which value failed: field() points at it inside the parameter
// struct that was checked (the first of field_count() values when a vector or quaternion is
// refused as a whole), and reason() is the message without the parameter's name, so that a
// host with its own names for the fields (an FMU) can name it.
class ControllerError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
  // `see_also`: another parameter the check involves (named at the end of the message).
  ControllerError(const std::string& name, const std::string& reason, const double* field,
             int field_count = 1, const double* see_also = nullptr,
             const std::string& see_also_name = "")
      : std::invalid_argument(name + reason + (see_also != nullptr ? " (see " + see_also_name + ")" : "")),
        reason_(reason), field_(field), count_(field_count), see_also_(see_also) {}

  const double* field() const { return field_; }  // nullptr: not about one parameter
  int field_count() const { return count_; }
  const double* see_also() const { return see_also_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
  const double* field_ = nullptr;
  int count_ = 0;
  const double* see_also_ = nullptr;
};

}  // namespace aerowrench::controller
