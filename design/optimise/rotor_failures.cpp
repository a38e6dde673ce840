#include "aerowrench/optimise/rotor_failures.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/wrench_set.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace aerowrench::optimise {

namespace {

RotorFailure analyse_failure(const Design& design, const std::vector<int>& failed,
                             const std::optional<RequiredWrenchSet>& task, double thrust_margin_N) {
  const Design remaining = without_rotors(design, failed);
  const Eigen::MatrixXd F = allocation_matrix(remaining);
  const OmniplusReport omni = check_omniplus(F);
  RotorFailure failure;
  failure.failed_rotors = failed;
  failure.rank_F = omni.rank;
  failure.cond_F = condition_number(F);
  failure.omniplus = omni.omniplus;
  failure.null_vector_min_entry = omni.min_entry;
  if (task) {
    // Hyperplane shifting needs at least 6 columns; fewer rotors cannot span the wrench space.
    if (F.cols() < 6) {
      failure.containment_margin_N = -std::numeric_limits<double>::infinity();
    } else {
      const Eigen::VectorXd m = Eigen::VectorXd::Constant(F.cols(), thrust_margin_N);
      failure.containment_margin_N = containment_margin(
          hyperplane_shifting(F, remaining.thrust_min_N() + m, remaining.thrust_max_N() - m),
          *task);
    }
  }
  return failure;
}

}  // namespace

std::vector<RotorFailure> rotor_failures(const Design& design, int failed_count,
                                         const std::optional<RequiredWrenchSet>& task,
                                         double thrust_margin_N) {
  const int n = design.rotor_count();
  if (failed_count < 1 || failed_count >= n)
    throw std::invalid_argument("rotor_failures: " + std::to_string(failed_count) +
                                " failed rotors of " + std::to_string(n) +
                                " (need 1 <= failed < rotors)");
  std::vector<int> failed(static_cast<std::size_t>(failed_count));
  for (int k = 0; k < failed_count; ++k) failed[static_cast<std::size_t>(k)] = k;
  std::vector<RotorFailure> failures;
  while (true) {
    failures.push_back(analyse_failure(design, failed, task, thrust_margin_N));
    int k = failed_count - 1;
    while (k >= 0 && failed[static_cast<std::size_t>(k)] == n - failed_count + k) --k;
    if (k < 0) break;
    ++failed[static_cast<std::size_t>(k)];
    for (int j = k + 1; j < failed_count; ++j)
      failed[static_cast<std::size_t>(j)] = failed[static_cast<std::size_t>(j - 1)] + 1;
  }
  return failures;
}

}  // namespace aerowrench::optimise
