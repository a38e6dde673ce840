// The inputs a table (--input-file, input_table.hpp) drives: each column bound to an input of
// a component that no connection feeds, set (fmi2SetReal/Integer/Boolean) before every step
// with the table's value at the step's start: Real inputs linearly interpolated, Integer,
// Enumeration and Boolean ones held from the last row at or before it.
#pragma once

#include "coupled_system.hpp"
#include "input_table.hpp"

#include <vector>

namespace aerowrench::cosim {

class TableInputs {
 public:
  TableInputs() = default;
  // A column is `component.variable`, or for a system of one component also the bare
  // variable name. Throws std::invalid_argument naming the file and the column when it names
  // no input, a String input, a connected one, or an Integer/Boolean column holds a value that
  // is not an integer (0/1 for a Boolean).
  TableInputs(InputTable table, CoupledSystem& system);

  // Sets every bound input to its value at `time` (allocates nothing).
  void apply(double time);

 private:
  struct Bound {
    FmuInstance* instance = nullptr;
    fmi2ValueReference vr = 0;
    ValueGroup group = ValueGroup::Real;
    size_t column = 0;
  };
  InputTable table_;
  std::vector<Bound> bound_;
};

}  // namespace aerowrench::cosim
