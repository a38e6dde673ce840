// The DroneController model (the adapter between the FMI glue and
// aerowrench::controller::FlightController), for the FMU's entry points (fmu_entry.cpp) and
// for hosts that run it in-process (fmu/bench).
#pragma once

#include <memory>

#include "aerowrench/fmu/model.hpp"

namespace aerowrench::fmu::drone_controller {

const ModelInfo& info();
// Throws DesignError when the packaged resources/design.json is unreadable or invalid.
std::unique_ptr<Model> make_model(const ModelContext& context);

}  // namespace aerowrench::fmu::drone_controller
