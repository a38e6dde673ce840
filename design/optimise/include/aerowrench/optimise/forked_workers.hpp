// Runs one job in several processes: MUMPS, Ipopt's linear solver, is not thread-safe, so a
// multi-start spreads its restarts over forked copies of the process instead of threads.
// Call it from a single-threaded process; the job shares its results through memory mapped
// MAP_SHARED before the call (restart_table.hpp).
#pragma once

#include <functional>

namespace aerowrench::optimise {

// The most workers run_in_forked_workers starts; beyond the cores they only share them.
constexpr int kMaxWorkers = 256;

// One worker per core this process may run on (its CPU affinity mask, at least 1).
int default_worker_count();

// Runs job() in workers - 1 forked children and in the caller, then waits for the children.
// A child ends with _exit: 0 when job() returned, 1 when it threw. Children that cannot be
// forked are not started. Returns how many children were started and did not exit with 0;
// rethrows what job() threw in the caller once the children are waited for. Throws
// std::invalid_argument unless 1 <= workers <= kMaxWorkers. `forked`, when given, runs in the
// caller once every child is forked, before its own job() (threads may start there).
int run_in_forked_workers(int workers, const std::function<void()>& job,
                          const std::function<void()>& forked = {});

}  // namespace aerowrench::optimise
