// Reference-counted dInitODE2 / dCloseODE: ODE's own counter is not thread-safe, so every plant
// holds one OdeLibrary and the count is guarded by a mutex. The first one installs ODE's
// error, debug and message handlers (process-wide in ODE): each throws OdeComplaint with ODE's
// message instead of letting ODE exit or abort the process.
#pragma once

#include "aerowrench/plant/plant_params.hpp"

namespace aerowrench {

class OdeComplaint : public PlantError {
 public:
  using PlantError::PlantError;
};

class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
  // ODE's per-thread data (collision caches); called on each stepping thread, cheap when present.
  static void prepare_thread();
};

}  // namespace aerowrench
