#include "library_probe.hpp"

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aerowrench::cosim {

void probe_load(const std::filesystem::path& library) {
  const pid_t child = fork();
  if (child < 0) {
    throw std::runtime_error("cannot load " + library.string() +
                             ": fork for a trial load failed: " + std::strerror(errno));
  }
  if (child == 0) _exit(dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL) != nullptr ? 0 : 1);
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
}

}  // namespace aerowrench::cosim
