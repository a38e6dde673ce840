#pragma once
// A design with some of its rotors removed (failed rotors, Tognon & Franchi's columns of F).
#include <vector>

#include "aerowrench/design/design.hpp"

namespace aerowrench {

// The design without the rotors `failed` (indices into design.rotors; hover_thrust dropped).
// Throws std::invalid_argument for an index out of range or repeated.
Design without_rotors(const Design& design, const std::vector<int>& failed);

}  // namespace aerowrench
