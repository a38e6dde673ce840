#include "realtime_pacer.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>

using namespace aerowrench::cosim;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
}  // namespace

TEST(RealtimePacer, WaitsForTheAbsoluteScheduleScaledByTheFactor) {
  RealtimePacer pacer(2.0);
  const Clock::time_point t0 = Clock::now();
  pacer.start();
  pacer.wait_for(0.2, nullptr);  // 0.2 s of sim time at 2x: due 0.1 s after start
  EXPECT_GE(seconds_since(t0), 0.1);
  pacer.wait_for(0.1, nullptr);  // already past: no wait
  EXPECT_LT(seconds_since(t0), 0.2 + 0.1);
  pacer.wait_for(0.4, nullptr);  // due 0.2 s after start, whatever the calls before took
  EXPECT_GE(seconds_since(t0), 0.2);
}

TEST(RealtimePacer, AnInterruptEndsTheWait) {
  RealtimePacer pacer(1.0);
  const volatile std::sig_atomic_t interrupted = SIGINT;
  const Clock::time_point t0 = Clock::now();
  pacer.start();
  pacer.wait_for(10.0, &interrupted);
  EXPECT_LT(seconds_since(t0), 1.0);
}
