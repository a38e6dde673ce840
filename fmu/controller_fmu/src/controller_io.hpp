// DroneController value references <-> the controller facade's inputs and command, and the
// flat record of one control step (for replaying the step history into a fresh controller).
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

// One step: t, dt, 19 sensor values, the use flag, 25 external reference values.
constexpr int kStepRecordSize = 47;
void pack_step(double t_s, double dt_s, const ControllerInputs& in, double* record);
ControllerInputs unpack_step(const double* record, double* t_s, double* dt_s);

}  // namespace aerowrench::fmu
