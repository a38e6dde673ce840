// The fixed-step co-simulation master: an SSP system of FMI 2.0 CS FMUs, stepped with a
// Jacobi or Gauss-Seidel scheme, per-connection delays, CSV results and LCM telemetry.
//
// Time grid t_k = start + k h, k = 0..N, N = (stop - start)/h (must be an integer within
// 1e-9 relative). The input applied by a connection y -> u over [t_k, t_k+1] is
//   Jacobi:                                    u = y(t_{k-m})
//   Gauss-Seidel, source stepped earlier:      u = y(t_{k+1-m})
//   Gauss-Seidel, source later (or itself):    u = y(t_{k-m})
// with m = round(delay / h) steps (nearest integer; a warning names the effective delay when
// the delay is not a multiple of h; m > N, a delay longer than the run, is an error) and
// y(t_j) = y(t_0) for j < 0.
#pragma once

#include "fmu.hpp"
#include "master_options.hpp"

#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aerowrench::cosim {

struct RunSummary {
  long steps_done = 0;
  double last_time = 0.0;    // time of the last row written
  bool interrupted = false;  // stopped early by the interrupt flag
};

class CoSimulation {
 public:
  // Loads the system and every FMU, resolves connections, parameters and columns. Throws
  // std::runtime_error / std::invalid_argument naming the cause; warnings go to `warn`.
  CoSimulation(const MasterOptions& options, std::function<void(const std::string&)> warn);
  ~CoSimulation();

  // Initialises and runs to the stop time, or until *interrupt becomes non-zero (checked
  // once per step; the instances are then terminated normally). With a realtime factor the
  // row of t_k is emitted no earlier than (t_k - start) / factor after t_0's (realtime_pacer.hpp). Throws FmuCallError on
  // fmi2Discard/Error/Fatal; the rows written so far reach the CSV file in every case.
  void run(const volatile std::sig_atomic_t* interrupt = nullptr);

  const std::vector<std::string>& columns() const;
  const RunSummary& summary() const;
  double start_time() const;
  double stop_time() const;
  double step_size() const;
  long step_count() const;
  Algorithm algorithm() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerowrench::cosim
