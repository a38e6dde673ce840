// The DroneController binding: every variable of modelDescription/DroneController.xml and the
// aerowrench::controller field it is, in one table per struct (binding.hpp). The adapter
// (controller_model.cpp) and the in-process benchmark host (fmu/bench) read and write the
// controller only through these tables, and library errors are named with the FMU's names
// through them. Not in a table: `design` (the design file, loaded by the adapter),
// `rotor_count` (the design's, calculated at initialisation), `design_fingerprint` (the plant's, checked by the adapter against its design), `actuation_state` (an Integer output the
// adapter writes from ControllerCommand::actuation) and `time`.
#pragma once

#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/fmu/binding.hpp"

namespace aerowrench::fmu::drone_controller {

// The controller's inputs; the external reference is used when external.use is true;
// rotor_health has an entry for every rotor channel, the design's rotor count of them are used.
struct ControllerInputs {
  controller::ControllerSensors sensors;
  controller::ExternalReference external;
  Eigen::Matrix<double, kMaxRotors, 1> rotor_health = Eigen::Matrix<double, kMaxRotors, 1>::Ones();
};

const Binding<controller::FlightControllerParams>& parameters();
const Binding<ControllerInputs>& inputs();
const Binding<controller::ControllerCommand>& outputs();

// Where a start value of DroneController.xml differs from the library default, with the
// reason; and the FlightControllerParams fields the FMU does not expose. binding_test checks
// both against the tables above.
extern const StartValueDifference kStartValueDifferences[];
extern const int kStartValueDifferenceCount;
extern const NotExposed kNotExposed[];
extern const int kNotExposedCount;

}  // namespace aerowrench::fmu::drone_controller
