// The one parallel map over the restarts of a multi-start (Park & Kim and omniplus): restart k
// is a pure function of k, run in forked workers (forked_workers.hpp) that claim restarts in
// index order through a shared table (restart_table.hpp). The result does not depend on the
// worker count: every decision between restarts is taken afterwards, on the complete list.
#pragma once

#include "aerowrench/optimise/progress_line.hpp"
#include "aerowrench/optimise/restart_table.hpp"

#include <chrono>
#include <functional>
#include <vector>

namespace aerowrench::optimise {

// Seconds of the steady clock from `start` to now (RestartRun::finished_s, a multi-start's time).
double seconds_since(std::chrono::steady_clock::time_point start);

// The worker count a multi-start uses for `requested` (0: one per core) and `restarts`.
int restart_worker_count(int requested, int restarts);

// run(k, start) for k = 0..restarts-1 over restart_worker_count(workers, restarts) processes;
// `start` is the common clock origin for RestartRun::finished_s. A restart whose worker died is
// run again in the caller. Returns the runs in index order. Forks: call it single-threaded.
// With a `progress` line, a thread of the caller keeps it drawn (restart_watcher.hpp) from the
// fork until the last run is in; the caller finishes the line.
std::vector<RestartRun> map_restarts(
    int restarts, int workers,
    const std::function<RestartRun(int, std::chrono::steady_clock::time_point)>& run,
    ProgressLine* progress = nullptr);

}  // namespace aerowrench::optimise
