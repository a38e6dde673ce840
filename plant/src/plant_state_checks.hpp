// The checks of a PlantState before Plant::restore_state applies it: every number finite, the
// quaternions of unit norm, the random generator in a state it can reach. Each throws
// PlantError naming the field. The fit to the plant (rotor count, time, rotor state) is checked
// by restore_state and RotorDynamics::set_state.
#pragma once

#include "aerowrench/plant/plant.hpp"

namespace aerowrench {

// | |q| - 1 | allowed in a restored quaternion: ODE keeps the body's quaternion normalised to
// rounding (~1e-16), measurement noise renormalises its product.
inline constexpr double kUnitQuaternionTolerance = 1e-9;

void check_plant_state(const PlantState& s);

}  // namespace aerowrench
