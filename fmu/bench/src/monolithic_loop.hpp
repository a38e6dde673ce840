// An SSP system of DronePlant and DroneController components (such as
// build/systems/pk_contact.ssp) run without FMI: the FMUs' own models (the adapters' Model
// objects with their binding tables, fmu/plant_fmu and fmu/controller_fmu, linked in) driven
// in-process, with no FMI call and no library loading, in the bundled master's Gauss-Seidel
// sequence on the grid t_k = start + k h:
//   init:   every model built from its start values and the SSD's bindings, then, once per
//           component, each in the SSD's order gets its connected inputs and is built again
//           (what the glue does when a master sets inputs in initialisation mode);
//   step k: each in the SSD's order gets its connected inputs and steps from t_k to t_k+1,
// so that the outputs equal the master's bit for bit, and only the FMI calls differ. The
// models' resources (designs) are the FMUs' resources/; an FMU built from another model
// description than the linked model is refused.
#pragma once

#include "aerowrench/fmu/logger.hpp"
#include "aerowrench/fmu/model.hpp"
#include "temp_dir.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace aerowrench::bench {

struct LoopOptions {
  std::filesystem::path system_file;  // .ssp or .ssd
  std::optional<double> stop_time;    // default: the SSD's DefaultExperiment
  std::vector<std::string> outputs;   // comp.var | comp.* ; empty: every output, as the master
};

class MonolithicLoop {
 public:
  // Throws std::invalid_argument / std::runtime_error naming the cause: a component that is
  // not DronePlant or DroneController, a connection delay, Jacobi, an unknown variable, a bad
  // parameter binding, an unknown output.
  explicit MonolithicLoop(const LoopOptions& options);
  ~MonolithicLoop();

  const std::vector<std::string>& column_names() const { return column_names_; }
  long step_count() const { return steps_; }

  // Runs from t_0 to the stop time, once; row(t, values) is called after t_0 and after every
  // step with the values of column_names() (a null callback: nothing is read). Throws
  // std::runtime_error naming the time when a model fails (the plant diverges),
  // std::logic_error when called a second time.
  template <class RowCallback>
  void run(RowCallback&& row) {
    initialise();
    emit(0, row);
    for (long k = 0; k < steps_; ++k) {
      step(k);
      emit(k + 1, row);
    }
  }

 private:
  struct Component;
  struct Link {
    const double* from;
    double* to;
    const fmu::VariableInfo* input;
  };

  void initialise();
  void step(long k);
  void send_inputs(const Component& c);
  template <class RowCallback>
  void emit(long k, RowCallback& row) {
    if constexpr (!std::is_same_v<std::decay_t<RowCallback>, std::nullptr_t>) {
      for (size_t i = 0; i < columns_.size(); ++i) values_[i] = *columns_[i];
      row(start_ + static_cast<double>(k) * step_, values_.data());
    }
  }

  std::unique_ptr<cosim::TempDir> unpacked_;  // the FMUs' resources (designs)
  fmu::Logger logger_;                        // logs nothing
  double start_ = 0.0, step_ = 0.0;
  long steps_ = 0;
  std::vector<std::unique_ptr<Component>> components_;  // in the SSD's order
  std::vector<const double*> columns_;
  std::vector<std::string> column_names_;
  std::vector<double> values_;
  bool ran_ = false;
};

}  // namespace aerowrench::bench
