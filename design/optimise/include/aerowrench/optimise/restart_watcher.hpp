// Keeps a ProgressLine up to date with a RestartTable while the restarts run: a thread of the
// calling process reads the table every 0.1 s (the table's slots are process-shared atomics, so
// it sees what every forked worker published). Start it only after the workers are forked.
#pragma once

#include "aerowrench/optimise/progress_line.hpp"
#include "aerowrench/optimise/restart_table.hpp"

#include <condition_variable>
#include <mutex>
#include <thread>

namespace aerowrench::optimise {

// The published restarts of `table`: how many, and the least objective of the converged ones
// (ties: the lower restart).
RestartTally tally_restarts(const RestartTable& table);

class RestartWatcher {
 public:
  RestartWatcher(const RestartTable& table, ProgressLine& line);
  // Draws the table once more (within the line's rate) and joins the thread.
  ~RestartWatcher();
  RestartWatcher(const RestartWatcher&) = delete;
  RestartWatcher& operator=(const RestartWatcher&) = delete;

 private:
  void watch();
  const RestartTable& table_;
  ProgressLine& line_;
  std::mutex mutex_;
  std::condition_variable stop_requested_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace aerowrench::optimise
