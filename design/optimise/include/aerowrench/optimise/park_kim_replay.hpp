// The decisions of the Park & Kim multi-start (park_kim.hpp), taken in restart order from runs
// that may have been made in parallel under a looser pruning bound.
// Restart k, run serially, is pruned when a design is kept before it and one of its objectives from
// the pruning iteration on exceeds bound_k = prune_ratio x (kept objective). A run made under any
// bound B >= bound_k follows the same iterates until it stops, so the serial outcome follows from
// it: pruned iff (it was stopped) or (its late objective maximum exceeds bound_k).
#pragma once

#include "aerowrench/optimise/park_kim.hpp"
#include "aerowrench/optimise/verification.hpp"

#include <Eigen/Core>
#include <limits>
#include <optional>

namespace aerowrench::optimise {

// What one restart's Ipopt run produced.
struct RestartRun {
  int status = 0;          // Ipopt::ApplicationReturnStatus
  bool converged = false;  // converged with a full solution x = [v_1..v_n, u_h]
  double objective = 0.0;  // sum u_h^{3/2} of the solution
  double late_objective_max = -std::numeric_limits<double>::infinity();  // ParkKimNlp::late_objective_max
  Eigen::VectorXd solution;
  std::optional<VerificationReport> verification;  // present when the runner verified the solution
};

class ParkKimReplay {
 public:
  explicit ParkKimReplay(double prune_ratio) : prune_ratio_(prune_ratio) {}

  int next() const { return next_; }  // the restart add() decides next
  // bound_next (+inf while nothing is kept); for any later restart it is an upper bound of its own.
  double prune_bound() const;
  // Whether the serial multi-start verifies restart next() given this run: converged, not pruned,
  // better than the kept design. Asked before all earlier restarts are added, the answer is true
  // whenever the final one is (the kept objective only drops).
  bool needs_verification(const RestartRun& run) const;
  // Decides restart next(); throws std::logic_error when it needs a verification the run lacks.
  RestartRecord add(const RestartRun& run);

  bool found() const { return kept_ >= 0; }
  int kept() const { return kept_; }  // restart of the kept design, -1 if none
  double kept_objective() const { return kept_objective_; }

 private:
  bool pruned(const RestartRun& run) const;
  double prune_ratio_;
  int next_ = 0;
  int kept_ = -1;
  double kept_objective_ = 0.0;
};

}  // namespace aerowrench::optimise
