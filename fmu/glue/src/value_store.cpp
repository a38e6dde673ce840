#include "aerowrench/fmu/value_store.hpp"

#include <stdexcept>

namespace aerowrench::fmu {

ValueStore::ValueStore(const ModelInfo& info)
    : info_(info), numbers_(info.vr_count, 0.0), strings_(info.vr_count) {
  reset_to_start();
}

void ValueStore::reset_to_start() {
  for (size_t i = 0; i < info_.variable_count; ++i) {
    const VariableInfo& v = info_.variables[i];
    numbers_[v.vr] = v.start_number;
    strings_[v.vr] = v.start_string;
  }
}

std::string describe(const VariableInfo& v) {
  return std::string("'") + v.name + "' (vr " + std::to_string(v.vr) + ")";
}

void check_parameter_ranges(const ValueStore& values) {
  const ModelInfo& info = values.info();
  for (size_t i = 0; i < info.variable_count; ++i) {
    const VariableInfo& v = info.variables[i];
    if (v.causality != Causality::Parameter) continue;
    const double x = values.real(v.vr);
    if (!(x >= v.min && x <= v.max)) {
      throw std::invalid_argument("initialisation: " + describe(v) + " = " + number_text(x) +
                                  " is outside its declared range [" + number_text(v.min) + ", " +
                                  number_text(v.max) + "]");
    }
  }
}

}  // namespace aerowrench::fmu
