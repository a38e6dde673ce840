// The glue's entry points (model.hpp) for DronePlant.fmu.
#include "drone_plant.hpp"

namespace aerowrench::fmu {

const ModelInfo& model_info() { return drone_plant::info(); }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return drone_plant::make_model(context);
}

}  // namespace aerowrench::fmu
