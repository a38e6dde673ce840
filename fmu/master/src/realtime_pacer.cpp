#include "realtime_pacer.hpp"

#include <algorithm>
#include <thread>

namespace aerowrench::cosim {

namespace {
constexpr std::chrono::milliseconds kSlice{50};  // the longest sleep between interrupt checks
}  // namespace

RealtimePacer::RealtimePacer(double factor) : factor_(factor), start_() {}

void RealtimePacer::start() { start_ = std::chrono::steady_clock::now(); }

void RealtimePacer::wait_for(double elapsed_s, const volatile std::sig_atomic_t* interrupt) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point due = start_ + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(elapsed_s / factor_));
  for (Clock::time_point now = Clock::now(); now < due; now = Clock::now()) {
    if (interrupt && *interrupt) return;
    std::this_thread::sleep_until(std::min(due, now + kSlice));
  }
}

}  // namespace aerowrench::cosim
