// DroneController parameters (value store) -> aerowrench::controller::FlightControllerParams.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/fmu/value_store.hpp"

namespace aerowrench::fmu {

// Throws ControllerError naming the parameter (unknown controller, allocator or reference name).
controller::FlightControllerParams controller_params(const ValueStore& values);

}  // namespace aerowrench::fmu
