// DroneController value references <-> the controller facade's inputs and command.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/fmu/value_store.hpp"

namespace aerowrench::fmu {

struct ControllerInputs {
  controller::ControllerSensors sensors;
  controller::ExternalReference external;
};

ControllerInputs read_inputs(const ValueStore& values);
// Rotor channels beyond the design's rotor count are written as zero.
void write_command(ValueStore& values, const controller::ControllerCommand& command);

}  // namespace aerowrench::fmu
