// The run-time state of a system: each component's instance, the values read back from it
// after every step, its connected inputs, and each connection's ring of past source values.
#pragma once

#include "fmu.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// Values read back from one component after each step, grouped by type for batched calls.
struct Observed {
  std::vector<fmi2ValueReference> real_vr, int_vr, bool_vr;
  std::vector<size_t> real_slot, int_slot, bool_slot;
  std::vector<fmi2Real> real_buf;
  std::vector<fmi2Integer> int_buf;
  std::vector<fmi2Boolean> bool_buf;
  std::vector<double> values;  // by slot
  std::map<std::string, size_t> slot_of;
};

// Connected inputs of one component, grouped by type; *_link index CoupledSystem::links.
struct Inputs {
  std::vector<fmi2ValueReference> real_vr, int_vr, bool_vr;
  std::vector<size_t> real_link, int_link, bool_link;
  std::vector<fmi2Real> real_val;
  std::vector<fmi2Integer> int_val;
  std::vector<fmi2Boolean> bool_val;
};

struct Component {
  std::string name;
  std::unique_ptr<FmuInstance> instance;
  Observed observed;
  Inputs inputs;
  size_t position = 0;  // in the Gauss-Seidel order
  std::vector<size_t> links_in, links_out;  // CoupledSystem::links ending / starting here
};

// One connection with the ring of its source's past values y(t_j), j = k+2-L .. k+1, where
// L = delay_steps + 2; a read before t_0 (j < 0) returns y(t_0).
struct Link {
  size_t source = 0, source_slot = 0, target = 0;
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

struct CoupledSystem {
  std::vector<Component> components;  // SSD order
  std::vector<size_t> order;           // Gauss-Seidel order (indices into components)
  std::vector<Link> links;
  std::vector<double> link_values;     // the value each link applies in the current step
};

// Adds `v` to the values read back from `c` (once per name); returns its slot. Throws
// std::invalid_argument for a String variable.
size_t observe(Component& c, const ScalarVariable& v);
// Reads every observed variable of `c` (fmi2GetReal/Integer/Boolean).
void read_observed(Component& c);
// Sets the connected inputs of `c` from `link_values` (fmi2SetReal/Integer/Boolean).
void send_inputs(Component& c, const std::vector<double>& link_values);
// Stores the current outputs of component `ci` as y(t_j) in the rings of its links.
void store_outputs(CoupledSystem& system, size_t ci, long j);

}  // namespace aerowrench::cosim
