// The one parallel map over restarts (Park & Kim and omniplus multi-starts): the shared restart
// table, the forked workers, the map, and both optimisers against a plain serial loop.
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/forked_workers.hpp"
#include "aerowrench/optimise/parallel_restarts.hpp"
#include "aerowrench/optimise/park_kim.hpp"
#include "aerowrench/optimise/park_kim_nlp.hpp"
#include "aerowrench/optimise/restart_table.hpp"
#include "aerowrench/optimise/tognon.hpp"
#include "park_kim_test_config.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>
#include <coin/IpReturnCodes.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

// Park & Kim's multi-start one restart after the other: every restart to Ipopt's end (a converged
// one again at the final epsilon), then the converged ones verified from the least objective up
// until one passes.
OptimisationResult plain_serial_multistart(const Design& base, const RequiredWrenchSet& rw,
                                           const ParkKimSettings& s) {
  OptimisationResult result;
  const RotorGeometry geometry = rotor_geometry(base);
  const int n = base.rotor_count();
  std::vector<std::pair<double, int>> converged;
  std::vector<Eigen::VectorXd> solutions;
  for (int k = 0; k < s.restarts; ++k) {
    Ipopt::SmartPtr<ParkKimNlp> nlp =
        new ParkKimNlp(geometry, rw, s.epsilon, park_kim_start(base, rw, s.seed, k));
    IpoptOutcome outcome = run_ipopt(nlp, s.ipopt);
    if (outcome.converged && nlp->solution().size() == 4 * n) {
      Ipopt::SmartPtr<ParkKimNlp> fine =
          new ParkKimNlp(geometry, rw, s.final_epsilon, nlp->solution());
      const IpoptOutcome refined = run_ipopt(fine, s.ipopt);
      if (refined.converged) {
        nlp = fine;
        outcome = refined;
      }
    }
    RestartRecord record;
    record.index = k;
    record.status = outcome.status_text;
    if (outcome.converged && nlp->solution().size() == 4 * n) {
      record.objective = nlp->solution_objective();
      converged.emplace_back(record.objective, k);
    }
    solutions.push_back(nlp->solution());
    result.restarts.push_back(record);
  }
  std::sort(converged.begin(), converged.end());
  for (const auto& [objective, k] : converged) {
    RestartRecord& record = result.restarts[static_cast<std::size_t>(k)];
    if (result.found) {
      record.reason = "not verified: worse than the kept design";
      continue;
    }
    const Design candidate =
        with_directions(base, solutions[static_cast<std::size_t>(k)].head(3 * n));
    const VerificationReport report = verify_design(candidate, rw, s.verification);
    record.verified = report.passed;
    record.reason = report.reason;
    if (!report.passed) continue;
    result.found = true;
    result.objective = objective;
    result.best_restart = k;
    result.solver_status = record.status;
    result.verification = report;
    result.design = candidate;
    result.design.hover_thrust_N = solutions[static_cast<std::size_t>(k)].tail(n);
  }
  return result;
}

void expect_identical(const OptimisationResult& a, const OptimisationResult& b) {
  ASSERT_EQ(a.found, b.found);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.best_restart, b.best_restart);
  EXPECT_EQ(a.solver_status, b.solver_status);
  EXPECT_EQ(a.verification.min_thrust_margin_N, b.verification.min_thrust_margin_N);
  EXPECT_EQ(a.verification.containment_margin_N, b.verification.containment_margin_N);
  EXPECT_EQ(a.design.hover_thrust_N, b.design.hover_thrust_N);
  ASSERT_EQ(a.design.rotors.size(), b.design.rotors.size());
  for (std::size_t i = 0; i < a.design.rotors.size(); ++i)
    EXPECT_EQ(a.design.rotors[i].direction_B, b.design.rotors[i].direction_B) << "rotor " << i;
  ASSERT_EQ(a.restarts.size(), b.restarts.size());
  for (std::size_t k = 0; k < a.restarts.size(); ++k) {
    EXPECT_EQ(a.restarts[k].index, b.restarts[k].index);
    EXPECT_EQ(a.restarts[k].status, b.restarts[k].status) << "restart " << k;
    EXPECT_EQ(a.restarts[k].verified, b.restarts[k].verified) << "restart " << k;
    EXPECT_EQ(a.restarts[k].objective, b.restarts[k].objective) << "restart " << k;
    EXPECT_EQ(a.restarts[k].reason, b.restarts[k].reason) << "restart " << k;
  }
}

}  // namespace

TEST(RestartTable, PublishedRunsComeBackBitForBitInEveryProcess) {
  RestartTable table(3);
  EXPECT_EQ(table.claim(), 0);
  EXPECT_FALSE(table.published(0).has_value());
  RestartRun run;
  run.status = Ipopt::Solve_Succeeded;
  run.converged = true;
  run.objective = std::nextafter(126.0, 127.0);
  run.finished_s = M_PI;
  run.solution = Eigen::VectorXd::LinSpaced(24, -1e-300, 1e300);
  const pid_t child = fork();
  if (child == 0) {
    table.publish(1, run);
    _exit(0);
  }
  ASSERT_GT(child, 0);
  int status = 1;
  waitpid(child, &status, 0);
  ASSERT_EQ(status, 0);
  const std::optional<RestartRun> back = table.published(1);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->status, run.status);
  EXPECT_TRUE(back->converged);
  EXPECT_EQ(back->objective, run.objective);
  EXPECT_EQ(back->finished_s, M_PI);
  EXPECT_EQ(back->solution, run.solution);
  EXPECT_EQ(table.claim(), 1);
  EXPECT_EQ(table.claim(), 2);
  EXPECT_EQ(table.claim(), -1);
  run.solution = Eigen::VectorXd::Zero(4 * kMaxRotors + 1);
  EXPECT_THROW(table.publish(2, run), std::length_error);
}

TEST(ForkedWorkers, EveryClaimIsRunOnceAndFailingChildrenAreCounted) {
  RestartTable table(40);
  const pid_t parent = getpid();
  const int failed = run_in_forked_workers(3, [&] {
    for (int k = table.claim(); k >= 0; k = table.claim()) {
      RestartRun run;
      run.status = k;
      run.objective = static_cast<double>(getpid());
      table.publish(k, run);
      usleep(2000);
    }
  });
  EXPECT_EQ(failed, 0);
  int by_parent = 0;
  for (int k = 0; k < 40; ++k) {
    ASSERT_TRUE(table.published(k).has_value()) << k;
    EXPECT_EQ(table.published(k)->status, k);
    by_parent += table.published(k)->objective == static_cast<double>(parent);
  }
  EXPECT_LT(by_parent, 40);  // the children took some
  EXPECT_EQ(run_in_forked_workers(3,
                                  [&] {
                                    if (getpid() != parent) throw std::runtime_error("child");
                                  }),
            2);
  EXPECT_THROW(run_in_forked_workers(2, [] { throw std::runtime_error("parent"); }),
               std::runtime_error);
}

// A worker whose parent is killed is killed too (it is gone or a zombie within 5 s).
TEST(ForkedWorkers, ChildrenDieWithTheirParent) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t parent = fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    const pid_t self = getpid();
    run_in_forked_workers(2, [&] {
      const pid_t me = getpid();
      if (me != self && write(fds[1], &me, sizeof me) != sizeof me) _exit(3);
      sleep(30);
    });
    _exit(0);
  }
  pid_t child = 0;
  ASSERT_EQ(read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  close(fds[0]);
  close(fds[1]);
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  const auto alive = [child] {
    std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
    std::string pid, name, state;
    return static_cast<bool>(stat >> pid >> name >> state) && state != "Z";
  };
  for (int i = 0; i < 50 && alive(); ++i) usleep(100000);
  EXPECT_FALSE(alive()) << "worker " << child << " outlived its parent";
  if (alive()) kill(child, SIGKILL);
}

TEST(ForkedWorkers, ACountOutsideOneToTheMaximumIsRefused) {
  int runs = 0;
  for (const int workers : {0, -1, kMaxWorkers + 1}) {
    EXPECT_THROW(run_in_forked_workers(workers, [&] { ++runs; }), std::invalid_argument) << workers;
  }
  EXPECT_EQ(runs, 0);
}

TEST(ForkedWorkers, DefaultCountFollowsTheCpuAffinity) {
  EXPECT_GE(default_worker_count(), 1);
  EXPECT_LE(default_worker_count(), static_cast<int>(std::thread::hardware_concurrency()));
  const pid_t child = fork();
  if (child == 0) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    _exit(sched_setaffinity(0, sizeof(one), &one) == 0 && default_worker_count() == 1 ? 0 : 1);
  }
  ASSERT_GT(child, 0);
  int status = 1;
  waitpid(child, &status, 0);
  EXPECT_EQ(status, 0);
}

// The clock the multi-starts report: a 50 ms sleep takes at least 50 ms of it.
TEST(MapRestarts, SecondsSinceMeasuresTheSteadyClock) {
  const auto start = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double s = seconds_since(start);
  EXPECT_GE(s, 0.050);
  EXPECT_LT(s, 5.0);
  EXPECT_GE(seconds_since(start), s);  // monotonic
}

TEST(MapRestarts, RunsEveryRestartOnceInIndexOrderAndRerunsTheOnesWhoseWorkerDied) {
  const pid_t parent = getpid();
  for (const int workers : {1, 2, 3}) {
    const std::vector<RestartRun> runs = map_restarts(12, workers, [&](int k, auto) {
      if (k == 5 && getpid() != parent) _exit(1);  // this worker dies; its restart is lost
      RestartRun run;
      run.status = k;
      run.objective = std::sqrt(static_cast<double>(k));
      return run;
    });
    ASSERT_EQ(runs.size(), 12u);
    for (int k = 0; k < 12; ++k) {
      EXPECT_EQ(runs[static_cast<std::size_t>(k)].status, k) << "workers " << workers;
      EXPECT_EQ(runs[static_cast<std::size_t>(k)].objective, std::sqrt(static_cast<double>(k)));
    }
  }
  EXPECT_EQ(restart_worker_count(0, 1), 1);
  EXPECT_EQ(restart_worker_count(3, 40), 3);
  EXPECT_EQ(restart_worker_count(8, 2), 2);
  EXPECT_EQ(restart_worker_count(0, 1000), std::min(default_worker_count(), kMaxWorkers));
}

TEST(ParkKimMultiStart, WorkersReachTheResultOfThePlainSerialLoop) {
  ParkKimConfig c = table1_config();
  c.settings.restarts = 13;  // restarts 8 and 12 converge at seed 1
  const OptimisationResult plain = plain_serial_multistart(c.base, c.task, c.settings);
  ASSERT_TRUE(plain.found);
  for (const int workers : {1, 2, 3}) {
    c.settings.workers = workers;
    SCOPED_TRACE("workers " + std::to_string(workers));
    expect_identical(optimise_park_kim(c.base, c.task, c.settings), plain);
  }
}

TEST(TognonMultiStart, TheDesignDoesNotDependOnTheWorkerCount) {
  const std::string path = source_path("design/configs/tognon_n7.json");
  TognonConfig c = parse_tognon_config(read_config_file(path), path);
  c.settings.restarts = 6;
  std::vector<TognonResult> results;
  for (const int workers : {1, 2, 3}) {
    c.settings.workers = workers;
    results.push_back(optimise_tognon(c.base, c.settings));
    ASSERT_TRUE(results.back().optimised.found);
  }
  for (const TognonResult& r : results) {
    EXPECT_EQ(r.optimised.best_restart, results[0].optimised.best_restart);
    EXPECT_EQ(r.optimised.objective, results[0].optimised.objective);
    EXPECT_EQ(allocation_matrix(r.optimised.design),
              allocation_matrix(results[0].optimised.design));
    for (std::size_t k = 0; k < r.optimised.restarts.size(); ++k)
      EXPECT_EQ(r.optimised.restarts[k].objective, results[0].optimised.restarts[k].objective) << k;
  }
}
