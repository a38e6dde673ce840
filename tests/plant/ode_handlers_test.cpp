// ODE's error, debug and message handlers (ode_library.hpp): a complaint that made ODE exit or
// abort the process becomes an OdeComplaint carrying ODE's message, and ODE stays usable. Each
// case runs in a child process, so that an abort shows as a failure.
#include "ode_library.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

namespace aerowrench {
namespace {

// Exits 0 when `call` throws an OdeComplaint whose message holds `expected` and ODE then still
// steps a world; 1 otherwise (an abort or exit(1) inside ODE fails the death test's match).
[[noreturn]] void complain_and_recover(const std::function<void()>& call,
                                       const std::string& expected) {
  OdeLibrary library;
  std::string message;
  try {
    call();
  } catch (const OdeComplaint& e) {
    message = e.what();
  }
  std::cerr << "message: " << message << "\n";
  dWorldID world = dWorldCreate();
  dBodyID body = dBodyCreate(world);
  dWorldSetGravity(world, 0, 0, -9.81);
  dWorldStep(world, 0.01);
  const bool fell = dBodyGetLinearVel(body)[2] < 0.0;
  dWorldDestroy(world);
  std::exit(message.find(expected) != std::string::npos && fell ? 0 : 1);
}

TEST(OdeHandlers, ANormalisationAssertIsAnOdeComplaintNotAnAbort) {
  EXPECT_EXIT(complain_and_recover(
                  [] {
                    dVector4 zero = {0, 0, 0, 0};
                    dNormalize4(zero);
                  },
                  "ODE internal error 1: assertion"),
              ::testing::ExitedWithCode(0), "");
}

TEST(OdeHandlers, AZeroQuaternionOnABodyIsAnOdeComplaint) {
  EXPECT_EXIT(complain_and_recover(
                  [] {
                    dWorldID world = dWorldCreate();
                    dBodyID body = dBodyCreate(world);
                    const dQuaternion zero = {0, 0, 0, 0};
                    try {
                      dBodySetQuaternion(body, zero);
                    } catch (...) {
                      dWorldDestroy(world);
                      throw;
                    }
                  },
                  "failed in dxNormalize4"),
              ::testing::ExitedWithCode(0), "");
}

TEST(OdeHandlers, ErrorsAndMessagesCarryTheirNumberAndText) {
  EXPECT_EXIT(
      complain_and_recover([] { dError(7, "bad %s %d", "thing", 3); }, "ODE error 7: bad thing 3"),
      ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(complain_and_recover([] { dMessage(2, "LCP internal error, s <= 0 (s=%.1f)", -1.0); },
                                   "ODE message 2: LCP internal error, s <= 0 (s=-1.0)"),
              ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace aerowrench
