// The controller parameters aerowrench-margins reads, by their DroneController FMU names
// (modelDescription/DroneController.xml), from `NAME=VALUE` and from SSP parameter sets (.ssv).
#pragma once

#include "aerowrench/controller/flight_controller.hpp"

#include <string>

namespace aerowrench::margins {

// Sets one parameter: controller, allocator, pose_k{p,d,i}_{position,attitude}[1..3].
// Throws std::invalid_argument naming the parameter (unknown name, bad index, bad number).
void set_parameter(controller::FlightControllerParams& params, const std::string& name,
                   const std::string& value);
// Every ssv:Parameter of the file's ParameterSet through set_parameter; errors name the file.
void read_parameter_set(controller::FlightControllerParams& params, const std::string& path);

}  // namespace aerowrench::margins
