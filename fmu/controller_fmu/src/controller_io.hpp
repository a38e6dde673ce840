// DroneController value references <-> the controller facade's inputs and command, through
// tables built once (value_tables.hpp) that point into this object: it does not move.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/fmu/value_store.hpp"
#include "aerowrench/fmu/value_tables.hpp"

namespace aerowrench::fmu {

struct ControllerInputs {
  controller::ControllerSensors sensors;
  controller::ExternalReference external;
};

class ControllerIo {
 public:
  explicit ControllerIo(int rotor_count);
  ControllerIo(const ControllerIo&) = delete;
  ControllerIo& operator=(const ControllerIo&) = delete;

  // The external reference is read only when use_external_reference is true.
  const ControllerInputs& read_inputs(const ValueStore& values);
  // Keeps `command` where command_table() points and writes its Boolean output.
  void write_command(ValueStore& values, const controller::ControllerCommand& command);
  // The Real outputs; rotor channels beyond the design's rotor count are zero.
  const OutputTable& command_table() const { return command_table_; }

 private:
  ControllerInputs inputs_;
  controller::ControllerCommand command_;
  InputTable sensor_table_, reference_table_;
  OutputTable command_table_;
};

}  // namespace aerowrench::fmu
