// The DronePlant binding: every variable of modelDescription/DronePlant.xml and the
// aerowrench::Plant field it is, in one table per struct (binding.hpp). The adapter
// (plant_model.cpp) and the in-process benchmark host (fmu/bench) read and write the plant
// only through these tables, and library errors are named with the FMU's names through them.
// Not in a table: `design` (the design file, loaded by the adapter), `rotor_count` (the
// design's, calculated at initialisation), `design_fingerprint` (the design's, design_fingerprint.hpp) and `time`.
#pragma once

#include "aerowrench/fmu/binding.hpp"
#include "aerowrench/plant/plant.hpp"

namespace aerowrench::fmu::drone_plant {

// The plant's inputs: the thrust commands and the disturbance (force and point from the
// inputs, the window from the parameters).
struct PlantInputs {
  RotorVector thrust_cmd_N;  // sized to the design's rotor count: channels beyond it are ignored
  DisturbanceParams disturbance;
};

const Binding<PlantParams>& parameters();
const Binding<PlantInputs>& inputs();
const Binding<PlantOutputs>& outputs();

// Where a start value of DronePlant.xml differs from the PlantParams default, with the reason;
// and the PlantParams fields the FMU does not expose. binding_test checks both against the
// tables above.
extern const StartValueDifference kStartValueDifferences[];
extern const int kStartValueDifferenceCount;
extern const NotExposed kNotExposed[];
extern const int kNotExposedCount;

}  // namespace aerowrench::fmu::drone_plant
