// Where an adapter keeps its variables: tables of (value reference, address) pairs built once,
// so that a step runs one short loop, not code per variable. The addresses must stay valid
// while the table is used (rebuild it with the object it points into). Quaternions are
// (w, x, y, z) in the modelDescription files and (x, y, z, w) in an Eigen quaternion's
// coefficients.
#pragma once

#include <vector>

#include "aerowrench/fmu/value_store.hpp"

namespace aerowrench::fmu {

// Output variables: the glue reads them at these addresses (Model::outputs).
class OutputTable {
 public:
  struct Entry {
    fmi2ValueReference vr;
    const double* source;
  };

  void add(fmi2ValueReference vr, const double* source) { entries_.push_back({vr, source}); }
  template <int N>
  void add(const fmi2ValueReference (&refs)[N], const double* first) {
    for (int i = 0; i < N; ++i) add(refs[i], first + i);
  }
  void add_wxyz(const fmi2ValueReference (&refs)[4], const double* xyzw) {
    for (int i = 0; i < 4; ++i) add(refs[i], xyzw + (i + 3) % 4);
  }
  size_t size() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

// Input variables: read() copies them from the value store to these addresses.
class InputTable {
 public:
  void add(fmi2ValueReference vr, double* target) { entries_.push_back({vr, target}); }
  template <int N>
  void add(const fmi2ValueReference (&refs)[N], double* first) {
    for (int i = 0; i < N; ++i) add(refs[i], first + i);
  }
  void add_wxyz(const fmi2ValueReference (&refs)[4], double* xyzw) {
    for (int i = 0; i < 4; ++i) add(refs[i], xyzw + (i + 3) % 4);
  }
  void read(const ValueStore& values) const {
    const double* numbers = values.numbers().data();
    for (const Entry& e : entries_) *e.target = numbers[e.vr];
  }
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    fmi2ValueReference vr;
    double* target;
  };
  std::vector<Entry> entries_;
};

}  // namespace aerowrench::fmu
