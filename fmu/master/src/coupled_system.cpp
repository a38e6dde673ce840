#include "coupled_system.hpp"

#include <cmath>
#include <stdexcept>

namespace aerowrench::cosim {

namespace {

ValueGroup group_of(const Component& c, const ScalarVariable& v) {
  switch (v.type) {
    case VarType::Real: return ValueGroup::Real;
    case VarType::Integer:
    case VarType::Enumeration: return ValueGroup::Integer;
    case VarType::Boolean: return ValueGroup::Boolean;
    case VarType::String: break;
  }
  throw std::invalid_argument(c.name + "." + v.name +
                              " is a String: not supported as a column or connection");
}

fmi2Real to_real(double x) { return x; }
fmi2Integer to_integer(double x) { return static_cast<fmi2Integer>(std::lround(x)); }
fmi2Boolean to_boolean(double x) { return x != 0.0 ? fmi2True : fmi2False; }

constexpr long kInitialisation = -1;  // a "step" whose inputs ignore the delays

// The values the inputs apply in step k.
template <class Value>
const Value* fill(InputGroup<Value>& g, long k, Value (*convert)(double)) {
  for (size_t i = 0; i < g.current.size(); ++i) g.values[i] = convert(*g.current[i]);
  if (k != kInitialisation) {
    for (const DelayedInput& d : g.delayed) g.values[d.index] = convert(d.link->at(k + d.offset));
  }
  return g.values.data();
}

void send(Component& c, long k) {
  Inputs& in = c.inputs;
  FmuInstance& fmu = *c.instance;
  fmu.set_real(in.real.vr.data(), in.real.vr.size(), fill(in.real, k, to_real));
  fmu.set_integer(in.integer.vr.data(), in.integer.vr.size(), fill(in.integer, k, to_integer));
  fmu.set_boolean(in.boolean.vr.data(), in.boolean.vr.size(), fill(in.boolean, k, to_boolean));
}

template <class Value>
void add_to(InputGroup<Value>& g, const ScalarVariable& v, size_t link) {
  g.vr.push_back(v.value_reference);
  g.link.push_back(link);
}

template <class Value>
void bind_sources(InputGroup<Value>& g, const CoupledSystem& system,
                  const std::function<long(const Link&)>& offset) {
  g.values.assign(g.vr.size(), Value{});
  g.current.clear();
  g.delayed.clear();
  for (size_t i = 0; i < g.link.size(); ++i) {
    const Link& link = system.links.at(g.link[i]);
    g.current.push_back(link.source_value);
    if (link.delay_steps > 0) g.delayed.push_back({i, &link, offset(link)});
  }
}

}  // namespace

const double* Observed::address(Slot slot) const {
  if (!sealed) throw std::logic_error("Observed::address before the system is sealed");
  switch (slot.group) {
    case ValueGroup::Real: return &real.at(slot.index);
    case ValueGroup::Integer: return &integer.at(slot.index);
    case ValueGroup::Boolean: break;
  }
  return &boolean.at(slot.index);
}

Slot observe(Component& c, const ScalarVariable& v) {
  Observed& o = c.observed;
  if (const auto it = o.slot_of.find(v.name); it != o.slot_of.end()) return it->second;
  if (o.sealed) throw std::logic_error("observe " + c.name + "." + v.name + " after sealing");
  const ValueGroup group = group_of(c, v);
  auto& vr = group == ValueGroup::Real      ? o.real_vr
             : group == ValueGroup::Integer ? o.int_vr
                                            : o.bool_vr;
  const Slot slot{group, vr.size()};
  vr.push_back(v.value_reference);
  o.slot_of[v.name] = slot;
  return slot;
}

void add_input(Component& c, const ScalarVariable& v, size_t link) {
  switch (group_of(c, v)) {
    case ValueGroup::Real: add_to(c.inputs.real, v, link); break;
    case ValueGroup::Integer: add_to(c.inputs.integer, v, link); break;
    case ValueGroup::Boolean: add_to(c.inputs.boolean, v, link); break;
  }
}

void seal(CoupledSystem& system, const std::function<long(const Link&)>& offset) {
  for (Component& c : system.components) {
    Observed& o = c.observed;
    o.real.assign(o.real_vr.size(), 0.0);
    o.integer.assign(o.int_vr.size(), 0.0);
    o.boolean.assign(o.bool_vr.size(), 0.0);
    o.int_buf.assign(o.int_vr.size(), 0);
    o.bool_buf.assign(o.bool_vr.size(), fmi2False);
    o.sealed = true;
    c.delayed_out.clear();
  }
  for (size_t l = 0; l < system.links.size(); ++l) {
    Link& link = system.links[l];
    link.source_value = system.components[link.source].observed.address(link.source_slot);
    link.allocate_ring();
    if (link.delay_steps > 0) system.components[link.source].delayed_out.push_back(l);
  }
  for (Component& c : system.components) {
    bind_sources(c.inputs.real, system, offset);
    bind_sources(c.inputs.integer, system, offset);
    bind_sources(c.inputs.boolean, system, offset);
  }
}

void read_observed(Component& c) {
  Observed& o = c.observed;
  c.instance->get_real(o.real_vr.data(), o.real_vr.size(), o.real.data());
  c.instance->get_integer(o.int_vr.data(), o.int_vr.size(), o.int_buf.data());
  c.instance->get_boolean(o.bool_vr.data(), o.bool_vr.size(), o.bool_buf.data());
  for (size_t i = 0; i < o.int_buf.size(); ++i) o.integer[i] = o.int_buf[i];
  for (size_t i = 0; i < o.bool_buf.size(); ++i) o.boolean[i] = o.bool_buf[i] ? 1.0 : 0.0;
}

void send_inputs(Component& c, long k) { send(c, k); }

void send_current_inputs(Component& c) { send(c, kInitialisation); }

void store_outputs(CoupledSystem& system, size_t ci, long j) {
  for (const size_t l : system.components[ci].delayed_out) {
    Link& link = system.links[l];
    link.store(j, *link.source_value);
  }
}

}  // namespace aerowrench::cosim
