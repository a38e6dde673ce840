// Reads groups of Real variables through the generated value-reference arrays (vr::name[N],
// see generate_variables.py): vectors, and quaternions in the order (w, x, y, z) of the
// modelDescription files. Any type with operator[] or a (w, x, y, z) constructor serves
// (Eigen vectors and quaternions).
#pragma once

#include "aerowrench/fmu/value_store.hpp"

namespace aerowrench::fmu {

template <int N, class Vector>
void get_reals(const ValueStore& values, const fmi2ValueReference (&refs)[N], Vector& out) {
  for (int i = 0; i < N; ++i) out[i] = values.real(refs[i]);
}

template <class Quaternion>
Quaternion get_quaternion(const ValueStore& values, const fmi2ValueReference (&refs)[4]) {
  return Quaternion(values.real(refs[0]), values.real(refs[1]), values.real(refs[2]),
                    values.real(refs[3]));
}

}  // namespace aerowrench::fmu
