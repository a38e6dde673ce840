#include "aerowrench/optimise/restart_table.hpp"

#include "aerowrench/design/design.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <new>
#include <stdexcept>
#include <system_error>

namespace aerowrench::optimise {

static_assert(std::atomic<int>::is_always_lock_free, "process-shared atomics must be lock-free");

namespace {

constexpr int kSolutionValues = 4 * kMaxRotors;

// Plain values only: nothing in shared memory may point into one process's heap.
struct Slot {
  std::atomic<int> ready{0};  // 1 once the fields below hold a published run
  int status = 0, solution_size = 0;
  bool converged = false;
  double objective = 0.0, finished_s = 0.0;
  double solution[kSolutionValues] = {};
};

}  // namespace

// The mapping holds the claim counter, then `restarts_` slots.
struct alignas(Slot) RestartTable::Shared {
  std::atomic<int> next_claim{0};
};

RestartTable::RestartTable(int restarts)
    : restarts_(restarts),
      bytes_(sizeof(Shared) +
             sizeof(Slot) * static_cast<std::size_t>(restarts > 0 ? restarts : 0)) {
  if (restarts < 0) throw std::invalid_argument("RestartTable: negative restart count");
  void* memory = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED)
    throw std::system_error(errno, std::generic_category(), "RestartTable: mmap");
  shared_ = new (memory) Shared();
  for (int k = 0; k < restarts; ++k) new (slot(k)) Slot();
}

RestartTable::~RestartTable() { munmap(shared_, bytes_); }

void* RestartTable::slot(int restart) const {
  return reinterpret_cast<char*>(shared_) + sizeof(Shared) +
         sizeof(Slot) * static_cast<std::size_t>(restart);
}

int RestartTable::claim() {
  const int k = shared_->next_claim.fetch_add(1);
  return k < restarts_ ? k : -1;
}

void RestartTable::publish(int restart, const RestartRun& run) {
  if (restart < 0 || restart >= restarts_)
    throw std::out_of_range("RestartTable::publish: no such restart");
  if (run.solution.size() > kSolutionValues)
    throw std::length_error("RestartTable::publish: solution too long");
  Slot& s = *static_cast<Slot*>(slot(restart));
  s.status = run.status;
  s.converged = run.converged;
  s.objective = run.objective;
  s.finished_s = run.finished_s;
  s.solution_size = static_cast<int>(run.solution.size());
  std::copy_n(run.solution.data(), s.solution_size, s.solution);  // an empty solution has no data()
  s.ready.store(1, std::memory_order_release);
}

std::optional<RestartRun> RestartTable::published(int restart) const {
  if (restart < 0 || restart >= restarts_)
    throw std::out_of_range("RestartTable::published: no such restart");
  const Slot& s = *static_cast<const Slot*>(slot(restart));
  if (s.ready.load(std::memory_order_acquire) == 0) return std::nullopt;
  RestartRun run;
  run.status = s.status;
  run.converged = s.converged;
  run.objective = s.objective;
  run.finished_s = s.finished_s;
  run.solution = Eigen::Map<const Eigen::VectorXd>(s.solution, s.solution_size);
  return run;
}

}  // namespace aerowrench::optimise
