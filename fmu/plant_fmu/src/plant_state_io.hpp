// aerowrench::PlantState <-> FMU state bytes, field by field.
#pragma once

#include "aerowrench/fmu/state_buffer.hpp"
#include "aerowrench/plant/plant.hpp"

namespace aerowrench::fmu::drone_plant {

void write_plant_state(const PlantState& s, StateWriter& out);
PlantState read_plant_state(StateReader& in);

}  // namespace aerowrench::fmu::drone_plant
