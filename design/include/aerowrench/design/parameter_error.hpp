// The error of a parameter check that says which value it refused, shared by the plant's and
// the controller's errors: field() points at the value inside the parameter struct that was
// checked (the first of field_count() values when a vector or quaternion is refused as a
// whole), see_also() at another parameter the check involves (or nullptr), and reason() is
// the message without the parameter's name. A host with its own names for the fields (an FMU)
// can so name them without rewriting the message; what() names the library's fields.
#pragma once

#include <string>

namespace aerowrench {

template <class Base>
class ParameterError : public Base {
 public:
  using Base::Base;
  ParameterError(const std::string& name, const std::string& reason, const double* field,
                 int field_count = 1, const double* see_also = nullptr,
                 const std::string& see_also_name = "")
      : Base(name + reason + (see_also != nullptr ? " (see " + see_also_name + ")" : "")),
        reason_(reason),
        field_(field),
        count_(field_count),
        see_also_(see_also) {}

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

}  // namespace aerowrench
