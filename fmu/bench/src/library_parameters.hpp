// The FMU parameters (DronePlant, DroneController modelDescription.xml) mapped by name onto the
// plant and controller libraries' parameter structs, for a host that calls the libraries
// directly. Every value comes from the model description's start values and the SSD's
// bindings (ParameterValues), never from the structs' own defaults: those differ in places
// (the controller's tool_offset_B is 0 in the FMU, 0.5 m in HybridGains).
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/plant/plant_params.hpp"
#include "parameter_values.hpp"

namespace aerowrench::bench {

// Throw PlantError / ControllerError / std::invalid_argument naming the parameter, and
// std::invalid_argument when the model description has a parameter not mapped here.
PlantParams plant_params(ParameterValues& values);
controller::FlightControllerParams controller_params(ParameterValues& values);

}  // namespace aerowrench::bench
