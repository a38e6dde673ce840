// The interface between the generic glue and one FMU adapter. The adapter maps value
// references to the library's structs through its binding tables (binding.hpp); it contains
// no physics.
#pragma once

#include <memory>
#include <string>

#include "aerowrench/fmu/logger.hpp"
#include "aerowrench/fmu/state_buffer.hpp"
#include "aerowrench/fmu/value_store.hpp"
#include "aerowrench/fmu/variable_table.hpp"

namespace aerowrench::fmu {

struct ModelContext {
  std::string resource_dir;  // local path of the unzipped resources/ folder, no trailing slash
  const Logger* logger;
};

class Model {
 public:
  virtual ~Model() = default;
  // Builds the library objects from the parameters and inputs in `values` and writes the
  // outputs at `start_time`. The glue calls it once per initialisation, when the outputs are
  // first needed (a get in initialisation mode, or fmi2ExitInitializationMode), and again
  // only when a value was set in initialisation mode after that. Throws std::exception with a
  // message naming the cause.
  virtual void initialize(ValueStore& values, double start_time) = 0;
  // Advances from t to t + h with the inputs in `values` and writes the outputs at t + h.
  virtual void do_step(ValueStore& values, double t, double h) = 0;
  // The internal state after initialize(); restore() follows an initialize() with the same
  // parameters.
  virtual void save(StateWriter& out) const = 0;
  virtual void restore(StateReader& in) = 0;
};

// Defined once per FMU by its adapter.
const ModelInfo& model_info();
// Throws std::exception with the reason when the FMU cannot be instantiated (for instance the
// default design in resources/ is unreadable or invalid).
std::unique_ptr<Model> create_model(const ModelContext& context);

}  // namespace aerowrench::fmu
