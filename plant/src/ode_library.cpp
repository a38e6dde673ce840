#include "ode_library.hpp"

#include "aerowrench/plant/plant_params.hpp"

#include <ode/ode.h>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <string>

namespace aerowrench {
namespace {

std::string ode_text(const char* kind, int number, const char* format, va_list arguments) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, arguments);
  return std::string("ODE ") + kind + " " + std::to_string(number) + ": " + text;
}

// dError and dDebug exit or abort when their handler returns, so the handlers throw: Debian's
// libode is C++ built with exceptions (it has unwind tables and uses __gxx_personality_v0),
// and the exception leaves ODE through the call that complained. ODE is not exception-safe
// there (a step's memory and the body may be half updated), so the plant checks what ODE would
// assert on before calling it, and a plant whose step threw stops stepping (Plant::advance_by).
void throw_ode_error(int number, const char* format, va_list arguments) {
  throw OdeComplaint(ode_text("error", number, format, arguments));
}
void throw_ode_debug(int number, const char* format, va_list arguments) {
  throw OdeComplaint(ode_text("internal error", number, format, arguments));
}
// dMessage reports a problem ODE carries on after (an LCP pivot it could not take): a step
// whose contact solution is wrong is refused as well, not passed on as a result.
void throw_ode_message(int number, const char* format, va_list arguments) {
  throw OdeComplaint(ode_text("message", number, format, arguments));
}

std::mutex& library_mutex() {
  static std::mutex mutex;
  return mutex;
}
int& library_users() {
  static int users = 0;
  return users;
}

}  // namespace

OdeLibrary::OdeLibrary() {
  std::lock_guard<std::mutex> lock(library_mutex());
  if (library_users() == 0) {
    if (dInitODE2(0) == 0) throw PlantError("ODE: dInitODE2 failed");
    dSetErrorHandler(throw_ode_error);
    dSetDebugHandler(throw_ode_debug);
    dSetMessageHandler(throw_ode_message);
  }
  ++library_users();
  prepare_thread();
}

OdeLibrary::~OdeLibrary() {
  std::lock_guard<std::mutex> lock(library_mutex());
  if (--library_users() == 0) {
    dCloseODE();
  }
}

void OdeLibrary::prepare_thread() {
  if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
    throw PlantError("ODE: dAllocateODEDataForThread failed");
  }
}

}  // namespace aerowrench
