#include "aerowrench/optimise/park_kim_replay.hpp"

#include <coin/IpReturnCodes.hpp>
#include <stdexcept>

namespace aerowrench::optimise {

double ParkKimReplay::prune_bound() const {
  return found() ? prune_ratio_ * kept_objective_ : std::numeric_limits<double>::infinity();
}

bool ParkKimReplay::pruned(const RestartRun& run) const {
  return found() && (run.status == Ipopt::User_Requested_Stop || run.late_objective_max > prune_bound());
}

bool ParkKimReplay::needs_verification(const RestartRun& run) const {
  return run.converged && !pruned(run) && (!found() || run.objective < kept_objective_);
}

RestartRecord ParkKimReplay::add(const RestartRun& run) {
  RestartRecord record;
  record.index = next_++;
  const bool stopped = pruned(run) || run.status == Ipopt::User_Requested_Stop;
  record.status = ipopt_status_name(stopped ? Ipopt::User_Requested_Stop : run.status);
  if (stopped) {
    record.reason = "pruned: objective above the pruning bound";
    return record;
  }
  if (!run.converged) return record;
  record.objective = run.objective;
  if (found() && !(run.objective < kept_objective_)) {
    record.reason = "not verified: worse than the kept design";
    return record;
  }
  if (!run.verification) throw std::logic_error("Park & Kim replay: restart needs a verification it lacks");
  record.verified = run.verification->passed;
  record.reason = run.verification->reason;
  if (record.verified) {
    kept_ = record.index;
    kept_objective_ = run.objective;
  }
  return record;
}

}  // namespace aerowrench::optimise
