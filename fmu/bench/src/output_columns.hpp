// The FMU outputs (DronePlant, DroneController variable names) located in the monolithic
// loop's own data: the plant's outputs and the controller's last command. Each column points
// at a double or bool that the loop keeps up to date, so a row is read without lookups.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/plant/plant.hpp"

#include <string>

namespace aerowrench::bench {

class ColumnSource {
 public:
  explicit ColumnSource(const double* real) : real_(real) {}
  explicit ColumnSource(const bool* flag) : flag_(flag) {}
  double value() const { return real_ != nullptr ? *real_ : (*flag_ ? 1.0 : 0.0); }

 private:
  const double* real_ = nullptr;
  const bool* flag_ = nullptr;
};

// `outputs` and `command` must outlive the column. Rotor channels at or beyond rotor_count
// read 0 (as the FMUs write them). Throw std::invalid_argument naming the output when the loop
// has no such output.
ColumnSource plant_output(const PlantOutputs& outputs, int rotor_count, const std::string& name);
ColumnSource controller_output(const controller::ControllerCommand& command, int rotor_count,
                               const std::string& name);

}  // namespace aerowrench::bench
