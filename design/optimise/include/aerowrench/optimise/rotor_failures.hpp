// Rotor failure analysis. A failed rotor gives no thrust, so the vehicle keeps the columns of F
// of its other rotors (Park & Kim eq. 4, Tognon & Franchi eq. 3). For each set of failed rotors:
// rank and cond(F) of the remaining columns, the omniplus test (Tognon & Franchi Prop. 1 /
// Cor. 2: rank 6 and a strictly positive null vector, so at least 7 remaining rotors) and, for a
// Park & Kim task, the containment margin of RW_total in AW of the remaining rotors (eqs. 8-13).
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/design/rotor_subset.hpp"

#include <optional>
#include <vector>

namespace aerowrench::optimise {

struct RotorFailure {
  std::vector<int> failed_rotors;  // indices into design.rotors, ascending
  int rank_F = 0;
  double cond_F = 0.0;  // of the remaining columns; +inf when their rank is below 6
  bool omniplus = false;
  double null_vector_min_entry = 0.0;  // min_i b_i of the LP's best null vector, max_i b_i = 1
  // With a task: min_j d_j - max_{w in RW_total} c_j^T w for AW of the remaining rotors with the
  // box shrunk by the thrust margin (>= 0: RW_total inside AW; -inf when rank < 6).
  std::optional<double> containment_margin_N;
};

// Every set of `failed_count` rotors, in lexicographic order of the indices. Throws
// std::invalid_argument unless 1 <= failed_count < rotor count.
std::vector<RotorFailure> rotor_failures(const Design& design, int failed_count,
                                         const std::optional<RequiredWrenchSet>& task,
                                         double thrust_margin_N = 0.0);

}  // namespace aerowrench::optimise
