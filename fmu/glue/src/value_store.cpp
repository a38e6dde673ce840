#include "aerowrench/fmu/value_store.hpp"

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

}  // namespace aerowrench::fmu
