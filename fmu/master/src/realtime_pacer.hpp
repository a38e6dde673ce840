// --realtime: holds the step loop back so that simulated time advances at most `factor`
// times as fast as wall time, against an absolute schedule (a late step does not shift the
// later ones, so no drift accumulates).
#pragma once

#include <chrono>
#include <csignal>

namespace aerowrench::cosim {

class RealtimePacer {
 public:
  explicit RealtimePacer(double factor);

  // Sim time 0 of the schedule is now.
  void start();
  // Sleeps until `elapsed_s` of sim time since start() is due (wall start + elapsed / factor),
  // in slices of at most 50 ms, returning early once *interrupt is non-zero.
  void wait_for(double elapsed_s, const volatile std::sig_atomic_t* interrupt) const;

 private:
  double factor_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace aerowrench::cosim
