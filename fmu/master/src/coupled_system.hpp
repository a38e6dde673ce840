// The run-time state of a system: each component's instance, the values read back from it
// after every step, its connected inputs and where each takes its value from, and the ring of
// past source values of each delayed connection.
#pragma once

#include "fmu.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// The fmi2Get/fmi2Set function family a variable is read or written with.
enum class ValueGroup { Real, Integer, Boolean };

// One observed value: its group and its index within the group.
struct Slot {
  ValueGroup group = ValueGroup::Real;
  size_t index = 0;
};

// Values read back from one component after each step, one batched fmi2Get per group, every
// value held as a double (fmi2GetReal writes `real` in place). Variables are added until the
// system is sealed; only then are addresses handed out, and they stay valid.
struct Observed {
  std::vector<fmi2ValueReference> real_vr, int_vr, bool_vr;
  std::vector<double> real, integer, boolean;
  std::vector<fmi2Integer> int_buf;
  std::vector<fmi2Boolean> bool_buf;
  std::map<std::string, Slot> slot_of;
  bool sealed = false;

  // The address of the value in `slot`; throws std::logic_error before seal().
  const double* address(Slot slot) const;
};

// One connection. A delayed one keeps the ring of its source's past values y(t_j),
// j = k+2-L .. k+1, where L = delay_steps + 2; a read before t_0 (j < 0) returns y(t_0).
struct Link {
  size_t source = 0, target = 0;
  Slot source_slot;
  const double* source_value = nullptr;  // the source's latest output, once sealed
  long delay_steps = 0;
  std::vector<double> ring;  // a power of two >= L entries: an index is a mask, not a division
  size_t mask = 0;
  void allocate_ring() {
    size_t n = 1;
    while (n < static_cast<size_t>(delay_steps) + 2) n <<= 1;
    ring.assign(n, 0.0);
    mask = n - 1;
  }
  double at(long j) const { return ring[static_cast<size_t>(std::max(j, 0L)) & mask]; }
  void store(long j, double value) { ring[static_cast<size_t>(j) & mask] = value; }
};

// An input whose link is delayed: in step k it applies the ring's y(t_{k + offset}).
struct DelayedInput {
  size_t index = 0;  // in its InputGroup
  const Link* link = nullptr;
  long offset = 0;
};

// Connected inputs of one component and one group, set with one batched fmi2Set. An input
// applies its source's latest output (the stepping order makes that y(t_k) or y(t_{k+1}))
// unless its link is delayed.
template <class Value>
struct InputGroup {
  std::vector<fmi2ValueReference> vr;
  std::vector<size_t> link;            // CoupledSystem::links
  std::vector<const double*> current;  // the sources' latest outputs, once sealed
  std::vector<DelayedInput> delayed;
  std::vector<Value> values;
};

struct Inputs {
  InputGroup<fmi2Real> real;
  InputGroup<fmi2Integer> integer;
  InputGroup<fmi2Boolean> boolean;
};

struct Component {
  std::string name;
  std::unique_ptr<FmuInstance> instance;
  Observed observed;
  Inputs inputs;
  size_t position = 0;              // in the Gauss-Seidel order
  std::vector<size_t> delayed_out;  // CoupledSystem::links with a delay starting here
};

struct CoupledSystem {
  std::vector<Component> components;  // SSD order
  std::vector<size_t> order;          // Gauss-Seidel order (indices into components)
  std::vector<Link> links;
};

// Adds `v` to the values read back from `c` (once per name); returns its slot. Throws
// std::invalid_argument for a String variable, std::logic_error once sealed.
Slot observe(Component& c, const ScalarVariable& v);
// Adds input `v` of `c`, fed by `system.links[link]`.
void add_input(Component& c, const ScalarVariable& v, size_t link);
// Ends the adding of variables: sizes the buffers and the rings, and points every link at its
// source's value and every input at its link; `offset(link)` is the ring offset j - k at which
// the stepping scheme reads a delayed link in step k.
void seal(CoupledSystem& system, const std::function<long(const Link&)>& offset);

// Reads every observed variable of `c` (fmi2GetReal/Integer/Boolean).
void read_observed(Component& c);
// Sets the connected inputs of `c` to their values in step k (fmi2SetReal/Integer/Boolean).
void send_inputs(Component& c, long k);
// Sets them to their sources' latest outputs, whatever the delay (initialisation).
void send_current_inputs(Component& c);
// Stores the current outputs of component `ci` as y(t_j) in the rings of its delayed links.
void store_outputs(CoupledSystem& system, size_t ci, long j);

}  // namespace aerowrench::cosim
