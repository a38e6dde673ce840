#include "aerowrench/optimise/parallel_restarts.hpp"

#include "aerowrench/optimise/forked_workers.hpp"
#include "aerowrench/optimise/restart_watcher.hpp"

#include <algorithm>
#include <optional>

namespace aerowrench::optimise {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int restart_worker_count(int requested, int restarts) {
  const int workers = requested > 0 ? requested : std::min(default_worker_count(), kMaxWorkers);
  return std::max(1, std::min(workers, restarts));
}

std::vector<RestartRun> map_restarts(
    int restarts, int workers,
    const std::function<RestartRun(int, std::chrono::steady_clock::time_point)>& run,
    ProgressLine* progress) {
  const auto start = std::chrono::steady_clock::now();
  RestartTable table(restarts);
  std::optional<RestartWatcher> watcher;  // declared after the table: joined before it goes
  run_in_forked_workers(
      restart_worker_count(workers, restarts),
      [&] {
        for (int k = table.claim(); k >= 0; k = table.claim()) table.publish(k, run(k, start));
      },
      [&] {
        if (progress) watcher.emplace(table, *progress);
      });
  std::vector<RestartRun> runs;
  for (int k = 0; k < restarts; ++k) {
    if (!table.published(k)) table.publish(k, run(k, start));  // its worker died
    runs.push_back(*table.published(k));
  }
  return runs;
}

}  // namespace aerowrench::optimise
