// The fingerprint of a design's physical content: equal for two files that describe the same
// vehicle whatever their file names, `name`, provenance, analysis, hover thrust, unknown keys
// or key order; different content gives a different fingerprint except with probability about
// 2^-31 per pair. The plant FMU outputs it, the controller FMU refuses a different one.
//
// FNV-1a, 64 bit (offset basis 14695981039346656037, prime 1099511628211), over the IEEE-754
// binary64 little-endian bytes of, in order: n (the rotor count), mass [kg], gravity [m/s^2],
// the inertia [kg m^2] row by row, then for each rotor in file order: position [m] (x, y, z),
// direction (x, y, z, as read: normalised unless unit to 1e-14), spin, drag_ratio [m],
// thrust_min [N], thrust_max [N], thrust_coefficient [N s^2/rad^2]; -0.0 is hashed as 0.0.
// The hash h gives the fingerprint 1 + h mod (2^31 - 1), in [1, 2^31 - 1]: a positive
// fmi2Integer, never 0.
#pragma once

#include <cstdint>

#include "aerowrench/design/design.hpp"

namespace aerowrench {

std::int32_t design_fingerprint(const Design& design);

}  // namespace aerowrench
