// DronePlant parameters (value store) -> aerowrench::PlantParams.
#pragma once

#include "aerowrench/fmu/value_store.hpp"
#include "aerowrench/plant/plant_params.hpp"

namespace aerowrench::fmu {

PlantParams plant_params(const ValueStore& values);

}  // namespace aerowrench::fmu
