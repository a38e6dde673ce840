#include "library_probe.hpp"

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aerowrench::cosim {

namespace {
constexpr int kLoaded = 0;
constexpr int kNotLoaded = 1;
}  // namespace

void probe_load(const std::filesystem::path& library) {
  const pid_t child = fork();
  if (child < 0) {
    throw std::runtime_error("cannot load " + library.string() +
                             ": fork for a trial load failed: " + std::strerror(errno));
  }
  if (child == 0) {
    // The default actions, so that a fault ends the child by its signal even when a handler
    // (a sanitizer's, the host's) would turn it into an exit code.
    for (const int fault : {SIGBUS, SIGSEGV, SIGILL, SIGFPE, SIGABRT}) std::signal(fault, SIG_DFL);
    _exit(dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL) != nullptr ? kLoaded : kNotLoaded);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error("cannot load " + library.string() +
                               ": waiting for the trial load failed: " + std::strerror(errno));
    }
  }
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    throw std::runtime_error("cannot load " + library.string() +
                             ": the FMU's shared library crashed the loader (" +
                             (name != nullptr ? std::string("SIG") + name
                                              : "signal " + std::to_string(WTERMSIG(status))) +
                             ")");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != kLoaded && WEXITSTATUS(status) != kNotLoaded) {
    throw std::runtime_error("cannot load " + library.string() +
                             ": the trial load of the FMU's shared library exited with code " +
                             std::to_string(WEXITSTATUS(status)));
  }
}

}  // namespace aerowrench::cosim
