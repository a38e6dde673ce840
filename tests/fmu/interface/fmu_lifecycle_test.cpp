// Loads a staged FMU (<stage>/binaries/linux64/<id>.so) with dlopen and runs instantiate/free
// cycles through the exported fmi2 functions; run under valgrind, any leak fails the test.
// usage: fmu_lifecycle_test <stage directory> <model identifier> <instantiate cycles> <init cycles>
#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "fmi2FunctionTypes.h"

namespace {

void quiet_logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

template <class F>
F* symbol(void* library, const char* name) {
  void* p = dlsym(library, name);
  if (p == nullptr) {
    std::fprintf(stderr, "missing symbol %s\n", name);
    std::exit(2);
  }
  return reinterpret_cast<F*>(p);
}

void check(fmi2Status status, const char* what) {
  if (status != fmi2OK) {
    std::fprintf(stderr, "%s returned %d\n", what, static_cast<int>(status));
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s STAGE ID CYCLES INIT_CYCLES\n", argv[0]);
    return 2;
  }
  const std::string stage = argv[1], id = argv[2];
  const int cycles = std::atoi(argv[3]), init_cycles = std::atoi(argv[4]);
  std::ifstream xml(stage + "/modelDescription.xml");
  std::stringstream text;
  text << xml.rdbuf();
  std::smatch match;
  const std::string description = text.str();
  if (!std::regex_search(description, match, std::regex("guid=\"([^\"]+)\""))) return 2;
  const std::string guid = match[1];
  const std::string resources = "file://" + stage + "/resources";

  void* library =
      dlopen((stage + "/binaries/linux64/" + id + ".so").c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    std::fprintf(stderr, "dlopen: %s\n", dlerror());
    return 2;
  }
  auto instantiate = symbol<fmi2InstantiateTYPE>(library, "fmi2Instantiate");
  auto free_instance = symbol<fmi2FreeInstanceTYPE>(library, "fmi2FreeInstance");
  auto setup = symbol<fmi2SetupExperimentTYPE>(library, "fmi2SetupExperiment");
  auto enter = symbol<fmi2EnterInitializationModeTYPE>(library, "fmi2EnterInitializationMode");
  auto exit_init = symbol<fmi2ExitInitializationModeTYPE>(library, "fmi2ExitInitializationMode");
  auto do_step = symbol<fmi2DoStepTYPE>(library, "fmi2DoStep");
  auto get_state = symbol<fmi2GetFMUstateTYPE>(library, "fmi2GetFMUstate");
  auto set_state = symbol<fmi2SetFMUstateTYPE>(library, "fmi2SetFMUstate");
  auto free_state = symbol<fmi2FreeFMUstateTYPE>(library, "fmi2FreeFMUstate");
  auto terminate = symbol<fmi2TerminateTYPE>(library, "fmi2Terminate");

  const fmi2CallbackFunctions callbacks = {quiet_logger, std::calloc, std::free, nullptr, nullptr};
  for (int i = 0; i < cycles; ++i) {
    fmi2Component c = instantiate("cycle", fmi2CoSimulation, guid.c_str(), resources.c_str(),
                                  &callbacks, fmi2False, fmi2False);
    if (c == nullptr) return 1;
    if (i < init_cycles) {
      check(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
      check(enter(c), "fmi2EnterInitializationMode");
      check(exit_init(c), "fmi2ExitInitializationMode");
      for (int k = 0; k < 10; ++k) check(do_step(c, k * 1e-3, 1e-3, fmi2True), "fmi2DoStep");
      fmi2FMUstate s = nullptr;
      check(get_state(c, &s), "fmi2GetFMUstate");
      check(do_step(c, 0.01, 1e-3, fmi2True), "fmi2DoStep");
      check(set_state(c, s), "fmi2SetFMUstate");
      check(free_state(c, &s), "fmi2FreeFMUstate");
      check(terminate(c), "fmi2Terminate");
    }
    free_instance(c);
  }
  // A failed instantiation (bad GUID) must not leak either.
  if (instantiate("bad", fmi2CoSimulation, "{bad}", resources.c_str(), &callbacks, fmi2False,
                  fmi2False) != nullptr) {
    return 1;
  }
  dlclose(library);
  std::printf("%s: %d instantiate/free cycles, %d with initialisation: OK\n", id.c_str(), cycles,
              init_cycles);
  return 0;
}
