#include "aerowrench/optimise/forked_workers.hpp"

#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace aerowrench::optimise {

int default_worker_count() {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof(allowed), &allowed) == 0 && CPU_COUNT(&allowed) > 0)
    return CPU_COUNT(&allowed);
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

int run_in_forked_workers(int workers, const std::function<void()>& job,
                          const std::function<void()>& forked) {
  if (workers < 1 || workers > kMaxWorkers) {
    throw std::invalid_argument("run_in_forked_workers: " + std::to_string(workers) +
                                " workers, not in [1, " + std::to_string(kMaxWorkers) + "]");
  }
  std::fflush(nullptr);  // so that no child, should it leave through exit(), writes it again
  std::vector<pid_t> children;
  const pid_t parent = getpid();
  for (int w = 1; w < workers; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      // A child dies with its parent instead of claiming restarts for nobody.
      if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(1);
      int code = 0;
      try {
        job();
      } catch (...) {
        code = 1;
      }
      _exit(code);
    }
    if (pid > 0) children.push_back(pid);
  }
  if (forked) forked();
  std::exception_ptr error;
  try {
    job();
  } catch (...) {
    error = std::current_exception();
  }
  int failed = 0;
  for (const pid_t pid : children) {
    int status = 0;
    pid_t waited = 0;
    do waited = waitpid(pid, &status, 0);
    while (waited < 0 && errno == EINTR);
    if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
  }
  if (error) std::rethrow_exception(error);
  return failed;
}

}  // namespace aerowrench::optimise
