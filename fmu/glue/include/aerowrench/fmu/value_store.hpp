// The current value of every scalar variable, indexed by value reference, initialised from
// the start values. The glue writes inputs and parameters into it; the adapter reads them and
// writes the outputs.
#pragma once

#include <string>
#include <vector>

#include "aerowrench/fmi2/number_format.hpp"
#include "aerowrench/fmu/variable_table.hpp"

namespace aerowrench::fmu {

class ValueStore {
 public:
  explicit ValueStore(const ModelInfo& info);

  void reset_to_start();
  double real(fmi2ValueReference vr) const { return numbers_[vr]; }
  int integer(fmi2ValueReference vr) const { return static_cast<int>(numbers_[vr]); }
  bool boolean(fmi2ValueReference vr) const { return numbers_[vr] != 0.0; }
  const std::string& string(fmi2ValueReference vr) const { return strings_[vr]; }

  void set_real(fmi2ValueReference vr, double v) { numbers_[vr] = v; }
  void set_integer(fmi2ValueReference vr, int v) { numbers_[vr] = v; }
  void set_boolean(fmi2ValueReference vr, bool v) { numbers_[vr] = v ? 1.0 : 0.0; }
  void set_string(fmi2ValueReference vr, std::string v) { strings_[vr] = std::move(v); }

  const ModelInfo& info() const { return info_; }
  std::vector<double>& numbers() { return numbers_; }
  std::vector<std::string>& strings() { return strings_; }
  const std::vector<double>& numbers() const { return numbers_; }
  const std::vector<std::string>& strings() const { return strings_; }

 private:
  const ModelInfo& info_;
  std::vector<double> numbers_;  // Real, Integer (exact up to 2^53) and Boolean values
  std::vector<std::string> strings_;
};

using fmi2::number_text;
// "'name' (vr N)", how messages name a variable.
std::string describe(const VariableInfo& v);
// Throws std::invalid_argument naming the first parameter whose value is outside its declared
// [min, max] (inputs are checked when they are set).
void check_parameter_ranges(const ValueStore& values);

}  // namespace aerowrench::fmu
