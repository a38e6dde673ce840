// Reference-counted dInitODE2 / dCloseODE: ODE's own counter is not thread-safe, so every plant
// holds one OdeLibrary and the count is guarded by a mutex.
#pragma once

namespace aerowrench {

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
