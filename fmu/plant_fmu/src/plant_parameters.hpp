// DronePlant parameters (value store) -> aerowrench::PlantParams.
#pragma once

#include <string>

#include "aerowrench/fmu/value_store.hpp"
#include "aerowrench/plant/plant_params.hpp"

namespace aerowrench::fmu {

PlantParams plant_params(const ValueStore& values);

// A message of the plant library with its parameter names (wall.distance_m) replaced by the
// FMU's (wall_distance), for the master's log.
std::string with_fmu_names(std::string message);

}  // namespace aerowrench::fmu
