// The runs of a multi-start in memory shared with forked worker processes (an anonymous shared
// mapping made before the fork): workers claim restarts in index order and publish their runs,
// and every process reads what the others published.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

namespace aerowrench::optimise {

// What one restart's local solve produced, in plain values.
struct RestartRun {
  int status = 0;            // Ipopt::ApplicationReturnStatus of the run
  bool converged = false;    // the run produced a usable solution
  double objective = 0.0;    // of the solution
  Eigen::VectorXd solution;  // at most 4 kMaxRotors values
  double finished_s = 0.0;   // when the run ended, seconds from the start of the multi-start
};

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
  // Throws std::length_error for a solution of more than 4 kMaxRotors values.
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
