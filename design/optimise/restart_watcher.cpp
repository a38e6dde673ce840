#include "aerowrench/optimise/restart_watcher.hpp"

#include <chrono>
#include <cmath>

namespace aerowrench::optimise {

RestartTally tally_restarts(const RestartTable& table) {
  RestartTally tally;
  tally.total = table.restarts();
  for (int k = 0; k < table.restarts(); ++k) {
    const std::optional<RestartRun> run = table.published(k);
    if (!run) continue;
    ++tally.done;
    if (!run->converged || !std::isfinite(run->objective)) continue;
    if (tally.best_restart < 0 || run->objective < tally.best) {
      tally.best = run->objective;
      tally.best_restart = k;
    }
  }
  return tally;
}

RestartWatcher::RestartWatcher(const RestartTable& table, ProgressLine& line)
    : table_(table), line_(line), thread_([this] { watch(); }) {}

RestartWatcher::~RestartWatcher() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_requested_.notify_one();
  thread_.join();
  line_.draw(tally_restarts(table_));
}

void RestartWatcher::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  do line_.draw(tally_restarts(table_));
  while (!stop_requested_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stop_; }));
}

}  // namespace aerowrench::optimise
