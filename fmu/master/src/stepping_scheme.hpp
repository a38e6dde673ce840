// One communication step [t_k, t_k+1] of a coupled system: which past value y(t_j) each
// connection applies, and in which order the components step (see cosim_master.hpp).
#pragma once

#include "coupled_system.hpp"
#include "master_options.hpp"

#include <memory>

namespace aerowrench::cosim {

class SteppingScheme {
 public:
  virtual ~SteppingScheme() = default;
  // The ring offset j - k of the value y(t_j) a delayed link applies in step k (seal()).
  virtual long ring_offset(const CoupledSystem& system, const Link& link) const = 0;
  // Steps every component from t_k = t to t + h and stores y(t_{k+1}) in the delayed links;
  // an undelayed link applies its source's latest output, y(t_k) or, once stepped, y(t_{k+1}).
  virtual void step(CoupledSystem& system, long k, double t, double h) = 0;
};

// Jacobi: every input from y(t_{k-m}), then all components step.
// Gauss-Seidel: components step in system.order; an input whose source already stepped
// uses y(t_{k+1-m}), otherwise y(t_{k-m}).
std::unique_ptr<SteppingScheme> make_stepping_scheme(Algorithm algorithm);

}  // namespace aerowrench::cosim
