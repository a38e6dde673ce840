#include "table_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

bool connected(const Component& c, fmi2ValueReference vr) {
  for (const auto* vrs : {&c.inputs.real.vr, &c.inputs.integer.vr, &c.inputs.boolean.vr}) {
    if (std::find(vrs->begin(), vrs->end(), vr) != vrs->end()) return true;
  }
  return false;
}

// The component and variable a column names (nullptr: none).
std::pair<Component*, const ScalarVariable*> named(CoupledSystem& system, const std::string& name) {
  if (system.components.size() == 1) {
    Component& only = system.components.front();
    if (const ScalarVariable* v = only.instance->model().find(name)) return {&only, v};
  }
  const size_t dot = name.find('.');
  for (Component& c : system.components) {
    if (dot != std::string::npos && name.compare(0, dot, c.name) == 0 && dot == c.name.size()) {
      return {&c, c.instance->model().find(name.substr(dot + 1))};
    }
  }
  return {nullptr, nullptr};
}

}  // namespace

TableInputs::TableInputs(InputTable table, CoupledSystem& system) : table_(std::move(table)) {
  for (size_t column = 0; column < table_.columns.size(); ++column) {
    const std::string& name = table_.columns[column];
    const std::string what = "input file " + table_.file.string() + ": column '" + name + "'";
    const auto [component, v] = named(system, name);
    if (v == nullptr) throw std::invalid_argument(what + " names no input");
    if (v->causality != Causality::Input) {
      throw std::invalid_argument(what + " names a " + causality_name(v->causality) +
                                  ", not an input");
    }
    if (v->type == VarType::String) {
      throw std::invalid_argument(what + ": String inputs cannot be given in a table");
    }
    if (connected(*component, v->value_reference)) {
      throw std::invalid_argument(what + ": the input is fed by a connection");
    }
    Bound b{component->instance.get(), v->value_reference, ValueGroup::Real, column};
    if (v->type != VarType::Real) {
      b.group = v->type == VarType::Boolean ? ValueGroup::Boolean : ValueGroup::Integer;
      for (size_t row = 0; row < table_.times.size(); ++row) {
        const double x = table_.values[row][column];
        const bool ok = b.group == ValueGroup::Boolean
                            ? (x == 0.0 || x == 1.0)
                            : (std::nearbyint(x) == x && std::fabs(x) <= 2147483647.0);
        if (!ok) {
          throw std::invalid_argument(what + ": row " + std::to_string(row + 1) + " is not " +
                                      (b.group == ValueGroup::Boolean ? "0 or 1" : "an integer"));
        }
      }
    }
    bound_.push_back(b);
  }
}

void TableInputs::apply(double time) {
  for (const Bound& b : bound_) {
    const double x = table_value(table_, b.column, time, b.group == ValueGroup::Real);
    if (b.group == ValueGroup::Real) {
      b.instance->set_real(&b.vr, 1, &x);
    } else if (b.group == ValueGroup::Integer) {
      const fmi2Integer i = static_cast<fmi2Integer>(x);
      b.instance->set_integer(&b.vr, 1, &i);
    } else {
      const fmi2Boolean flag = x != 0.0 ? fmi2True : fmi2False;
      b.instance->set_boolean(&b.vr, 1, &flag);
    }
  }
}

}  // namespace aerowrench::cosim
