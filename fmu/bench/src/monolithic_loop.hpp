// A DronePlant + DroneController SSP system (such as build/systems/pk_contact.ssp) run without
// FMI: the plant and controller libraries called directly in one process, in the bundled
// master's Gauss-Seidel sequence with the controller first, on the grid t_k = start + k h:
//   init:  plant from its parameters; command = controller.step(t_0, 0, sensors(t_0))
//   step k: command = controller.step(t_k, h, sensors(t_k)); plant.advance_to(t_k+1 - start)
// (the controller FMU's fmi2ExitInitializationMode step and its doStep on the inputs at t_k;
// the plant FMU holds the command over [t_k, t_k+1]), so that the outputs equal the master's bit
// for bit. The parameters come from the FMUs'
// modelDescription.xml start values and the SSD's bindings (library_parameters.hpp), the
// designs from the FMUs' resources; only systems whose connections and inputs this loop can
// reproduce exactly are accepted.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/plant/plant.hpp"
#include "output_columns.hpp"
#include "temp_dir.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

namespace aerowrench::bench {

struct LoopOptions {
  std::filesystem::path system_file;    // .ssp or .ssd
  std::optional<double> stop_time;      // default: the SSD's DefaultExperiment
  std::vector<std::string> outputs;     // comp.var | comp.* ; empty: every output, as the master
};

class MonolithicLoop {
 public:
  // Throws std::invalid_argument / std::runtime_error (or the libraries' errors) naming the
  // cause: an unsupported system (other components, connections, delays, Jacobi, the plant
  // stepped first, a driven disturbance or external reference), an unmapped parameter or output.
  explicit MonolithicLoop(const LoopOptions& options);
  ~MonolithicLoop();

  const std::vector<std::string>& column_names() const { return column_names_; }
  long step_count() const { return steps_; }

  // Runs from t_0 to the stop time, once; row(t, values) is called after t_0 and after every
  // step with the values of column_names() (a null callback: nothing is read). Throws
  // std::runtime_error naming the time when the plant diverges, std::logic_error when called
  // a second time.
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
  void initialise();
  void step(long k);
  controller::ControllerSensors sensors() const;
  template <class RowCallback>
  void emit(long k, RowCallback& row) {
    if constexpr (!std::is_same_v<std::decay_t<RowCallback>, std::nullptr_t>) {
      for (size_t i = 0; i < columns_.size(); ++i) values_[i] = columns_[i].value();
      row(start_ + static_cast<double>(k) * step_, values_.data());
    }
  }

  std::unique_ptr<cosim::TempDir> unpacked_;  // the FMUs' resources (designs)
  double start_ = 0.0, step_ = 0.0;
  long steps_ = 0;
  std::optional<Design> plant_design_, controller_design_;
  PlantParams plant_params_;
  controller::FlightControllerParams controller_params_;
  std::optional<Plant> plant_;
  std::optional<controller::FlightController> controller_;
  controller::ControllerCommand command_;
  std::vector<ColumnSource> columns_;
  std::vector<std::string> column_names_;
  std::vector<double> values_;
  bool ran_ = false;
};

}  // namespace aerowrench::bench
