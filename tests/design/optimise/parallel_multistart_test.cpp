// The Park & Kim multi-start over forked workers: the replayed decisions, the shared restart
// table, the workers, and the result against a plain one-restart-after-the-other loop.
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/forked_workers.hpp"
#include "aerowrench/optimise/park_kim.hpp"
#include "aerowrench/optimise/park_kim_nlp.hpp"
#include "aerowrench/optimise/park_kim_replay.hpp"
#include "aerowrench/optimise/restart_table.hpp"
#include "park_kim_test_config.hpp"
#include "reference_designs.hpp"

#include <coin/IpReturnCodes.hpp>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

RestartRun converged_run(double objective, bool passes) {
  RestartRun run;
  run.status = Ipopt::Solve_Succeeded;
  run.converged = true;
  run.objective = objective;
  run.late_objective_max = objective;
  run.solution = Eigen::VectorXd::Constant(24, objective);
  VerificationReport report;
  report.passed = passes;
  report.reason = passes ? "" : "1 of 2002 required wrenches are outside AW";
  run.verification = report;
  return run;
}

RestartRun stopped_run(int status, double late_objective_max) {
  RestartRun run;
  run.status = status;
  run.late_objective_max = late_objective_max;
  return run;
}

// The multi-start as it ran before it had workers: restart after restart, each under a fixed
// bound from the design kept so far, verifying only a converged restart that beats it.
OptimisationResult plain_serial_multistart(const Design& base, const RequiredWrenchSet& rw, const ParkKimSettings& s) {
  OptimisationResult result;
  const RotorGeometry geometry = rotor_geometry(base);
  const int n = base.rotor_count();
  for (int k = 0; k < s.restarts; ++k) {
    Ipopt::SmartPtr<ParkKimNlp> nlp = new ParkKimNlp(geometry, rw, s.epsilon, park_kim_start(base, rw, s.seed, k));
    if (result.found) {
      const double bound = s.prune_ratio * result.objective;
      nlp->set_pruning([bound] { return bound; }, s.prune_iteration);
    }
    const IpoptOutcome outcome = run_ipopt(nlp, s.ipopt);
    RestartRecord record;
    record.index = k;
    record.status = outcome.status_text;
    if (outcome.status_text == "User_Requested_Stop") record.reason = "pruned: objective above the pruning bound";
    if (outcome.converged && nlp->solution().size() == 4 * n) {
      record.objective = nlp->solution_objective();
      const bool better = !result.found || record.objective < result.objective;
      const Design candidate = with_directions(base, nlp->solution().head(3 * n));
      const VerificationReport report = better ? verify_design(candidate, rw, s.verification) : VerificationReport{};
      record.verified = report.passed;
      record.reason = better ? report.reason : "not verified: worse than the kept design";
      if (report.passed) {
        result.found = true;
        result.objective = record.objective;
        result.best_restart = k;
        result.solver_status = outcome.status_text;
        result.verification = report;
        result.design = candidate;
        result.design.hover_thrust_N = nlp->solution().tail(n);
      }
    }
    result.restarts.push_back(record);
  }
  return result;
}

void expect_identical(const OptimisationResult& a, const OptimisationResult& b) {
  ASSERT_EQ(a.found, b.found);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.best_restart, b.best_restart);
  EXPECT_EQ(a.solver_status, b.solver_status);
  EXPECT_EQ(a.verification.min_thrust_margin_N, b.verification.min_thrust_margin_N);
  EXPECT_EQ(a.verification.points, b.verification.points);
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

TEST(ParkKimReplay, KeepsTheBestVerifiedRunAndPrunesAboveRatioTimesIt) {
  ParkKimReplay replay(1.05);
  EXPECT_EQ(replay.prune_bound(), INFINITY);
  EXPECT_EQ(replay.add(stopped_run(Ipopt::Maximum_Iterations_Exceeded, 900.0)).status, "Maximum_Iterations_Exceeded");
  EXPECT_FALSE(replay.found());
  const RestartRecord failed = replay.add(converged_run(120.0, false));
  EXPECT_FALSE(failed.verified);
  EXPECT_EQ(failed.reason, "1 of 2002 required wrenches are outside AW");
  EXPECT_TRUE(replay.add(converged_run(130.0, true)).verified);
  EXPECT_EQ(replay.kept(), 2);
  EXPECT_DOUBLE_EQ(replay.prune_bound(), 1.05 * 130.0);
  // Late objective exactly at the bound: the serial run's `objective <= bound` keeps it going.
  const RestartRecord at_bound = replay.add(stopped_run(Ipopt::Maximum_Iterations_Exceeded, 1.05 * 130.0));
  EXPECT_EQ(at_bound.status, "Maximum_Iterations_Exceeded");
  RestartRun above_bound = converged_run(125.0, true);
  above_bound.late_objective_max = 140.0;  // it passed above 136.5 before converging
  const RestartRecord above = replay.add(above_bound);
  EXPECT_EQ(above.status, "User_Requested_Stop");
  EXPECT_EQ(above.reason, "pruned: objective above the pruning bound");
  EXPECT_EQ(above.objective, 0.0);
  const RestartRecord worse = replay.add(converged_run(131.0, true));
  EXPECT_EQ(worse.reason, "not verified: worse than the kept design");
  EXPECT_FALSE(worse.verified);
  EXPECT_EQ(replay.add(stopped_run(Ipopt::User_Requested_Stop, 100.0)).status, "User_Requested_Stop");
  EXPECT_TRUE(replay.add(converged_run(126.0, true)).verified);
  EXPECT_EQ(replay.kept(), 7);
  EXPECT_EQ(replay.next(), 8);
}

TEST(ParkKimReplay, VerificationIsAskedForWheneverTheFullReplayNeedsIt) {
  ParkKimReplay early(1.05), late(1.05);
  late.add(converged_run(130.0, true));
  RestartRun better = converged_run(128.0, true);
  better.verification.reset();
  EXPECT_TRUE(early.needs_verification(better));  // nothing kept yet
  EXPECT_TRUE(late.needs_verification(better));
  EXPECT_FALSE(late.needs_verification(converged_run(130.0, true)));  // ties keep the earlier restart
  EXPECT_THROW(late.add(better), std::logic_error);
}

TEST(RestartTable, PublishedRunsComeBackBitForBitInEveryProcess) {
  RestartTable table(3);
  EXPECT_EQ(table.claim(), 0);
  EXPECT_FALSE(table.published(0).has_value());
  RestartRun run = converged_run(std::nextafter(126.0, 127.0), false);
  run.verification->cond_F = M_PI;
  run.verification->min_thrust_margin_N = -1e-300;
  run.verification->points = 2002;
  run.late_objective_max = INFINITY;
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
  EXPECT_EQ(back->objective, run.objective);
  EXPECT_EQ(back->late_objective_max, INFINITY);
  EXPECT_EQ(back->solution, run.solution);
  ASSERT_TRUE(back->verification.has_value());
  EXPECT_EQ(back->verification->cond_F, M_PI);
  EXPECT_EQ(back->verification->min_thrust_margin_N, -1e-300);
  EXPECT_EQ(back->verification->points, 2002);
  EXPECT_EQ(back->verification->reason, run.verification->reason);
  EXPECT_EQ(table.claim(), 1);
  EXPECT_EQ(table.claim(), 2);
  EXPECT_EQ(table.claim(), -1);
  run.verification->reason = std::string(300, 'x');
  EXPECT_THROW(table.publish(2, run), std::length_error);
  run.verification.reset();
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
  EXPECT_EQ(run_in_forked_workers(3, [&] {
              if (getpid() != parent) throw std::runtime_error("child");
            }),
            2);
  EXPECT_THROW(run_in_forked_workers(2, [] { throw std::runtime_error("parent"); }), std::runtime_error);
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

TEST(ParkKimMultiStart, WorkersReachTheResultOfThePlainSerialLoop) {
  ParkKimConfig c = table1_config();
  c.settings.restarts = 14;  // kept designs at 8 and 12, pruned, unpruned and unverified restarts
  const OptimisationResult plain = plain_serial_multistart(c.base, c.task, c.settings);
  ASSERT_TRUE(plain.found);
  EXPECT_EQ(plain.best_restart, 12);
  for (const int workers : {1, 2, 3}) {
    c.settings.workers = workers;
    SCOPED_TRACE("workers " + std::to_string(workers));
    expect_identical(optimise_park_kim(c.base, c.task, c.settings), plain);
  }
}
