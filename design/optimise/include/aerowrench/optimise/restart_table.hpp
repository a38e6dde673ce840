// The runs of a multi-start in memory shared with forked worker processes (an anonymous shared
// mapping made before the fork): workers claim restarts in index order and publish their runs,
// and every process reads what the others published.
#pragma once

#include "aerowrench/optimise/park_kim_replay.hpp"

#include <cstddef>
#include <optional>

namespace aerowrench::optimise {

class RestartTable {
 public:
  // Throws std::system_error when the mapping fails.
  explicit RestartTable(int restarts);
  ~RestartTable();
  RestartTable(const RestartTable&) = delete;
  RestartTable& operator=(const RestartTable&) = delete;

  int restarts() const { return restarts_; }
  // The lowest restart no process has claimed yet (then it is claimed), -1 when none is left.
  int claim();
  // Throws std::length_error for a solution of more than 4 kMaxRotors values or a verification
  // reason of 256 characters or more.
  void publish(int restart, const RestartRun& run);
  std::optional<RestartRun> published(int restart) const;

 private:
  struct Shared;
  void* slot(int restart) const;
  int restarts_;
  std::size_t bytes_;
  Shared* shared_;
};

}  // namespace aerowrench::optimise
