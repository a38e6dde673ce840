// The glue's entry points (model.hpp) for DroneController.fmu.
#include "drone_controller.hpp"

namespace aerowrench::fmu {

const ModelInfo& model_info() { return drone_controller::info(); }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return drone_controller::make_model(context);
}

}  // namespace aerowrench::fmu
