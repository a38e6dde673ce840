#include "coupled_system.hpp"

#include <cmath>
#include <stdexcept>

namespace aerowrench::cosim {

size_t observe(Component& c, const ScalarVariable& v) {
  Observed& o = c.observed;
  if (const auto it = o.slot_of.find(v.name); it != o.slot_of.end()) return it->second;
  const size_t slot = o.values.size();
  switch (v.type) {
    case VarType::Real:
      o.real_vr.push_back(v.value_reference);
      o.real_slot.push_back(slot);
      break;
    case VarType::Integer:
    case VarType::Enumeration:
      o.int_vr.push_back(v.value_reference);
      o.int_slot.push_back(slot);
      break;
    case VarType::Boolean:
      o.bool_vr.push_back(v.value_reference);
      o.bool_slot.push_back(slot);
      break;
    case VarType::String:
      throw std::invalid_argument(c.name + "." + v.name +
                                  " is a String: not supported as a column or connection");
  }
  o.values.push_back(0.0);
  o.slot_of[v.name] = slot;
  return slot;
}

void read_observed(Component& c) {
  Observed& o = c.observed;
  o.real_buf.resize(o.real_vr.size());
  o.int_buf.resize(o.int_vr.size());
  o.bool_buf.resize(o.bool_vr.size());
  c.instance->get_real(o.real_vr.data(), o.real_vr.size(), o.real_buf.data());
  c.instance->get_integer(o.int_vr.data(), o.int_vr.size(), o.int_buf.data());
  c.instance->get_boolean(o.bool_vr.data(), o.bool_vr.size(), o.bool_buf.data());
  for (size_t i = 0; i < o.real_slot.size(); ++i) o.values[o.real_slot[i]] = o.real_buf[i];
  for (size_t i = 0; i < o.int_slot.size(); ++i) o.values[o.int_slot[i]] = o.int_buf[i];
  for (size_t i = 0; i < o.bool_slot.size(); ++i) o.values[o.bool_slot[i]] = o.bool_buf[i] ? 1.0 : 0.0;
}

void send_inputs(Component& c, const std::vector<double>& link_values) {
  Inputs& in = c.inputs;
  for (size_t i = 0; i < in.real_link.size(); ++i) in.real_val[i] = link_values[in.real_link[i]];
  for (size_t i = 0; i < in.int_link.size(); ++i) {
    in.int_val[i] = static_cast<fmi2Integer>(std::lround(link_values[in.int_link[i]]));
  }
  for (size_t i = 0; i < in.bool_link.size(); ++i) {
    in.bool_val[i] = link_values[in.bool_link[i]] != 0.0 ? fmi2True : fmi2False;
  }
  c.instance->set_real(in.real_vr.data(), in.real_vr.size(), in.real_val.data());
  c.instance->set_integer(in.int_vr.data(), in.int_vr.size(), in.int_val.data());
  c.instance->set_boolean(in.bool_vr.data(), in.bool_vr.size(), in.bool_val.data());
}

void store_outputs(CoupledSystem& system, size_t ci, long j) {
  const Component& c = system.components[ci];
  for (const size_t l : c.links_out) {
    Link& link = system.links[l];
    link.store(j, c.observed.values[link.source_slot]);
  }
}

}  // namespace aerowrench::cosim
