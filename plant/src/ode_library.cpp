#include "ode_library.hpp"

#include "aerowrench/plant/plant_params.hpp"

#include <ode/ode.h>
#include <mutex>

namespace aerowrench {
namespace {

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
  if (library_users() == 0 && dInitODE2(0) == 0) {
    throw PlantError("ODE: dInitODE2 failed");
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
