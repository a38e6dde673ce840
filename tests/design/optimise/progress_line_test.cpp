// The progress line of the multi-starts: its text, its rate, its end, and the watcher that keeps
// it drawn from the shared restart table while forked workers run the restarts.
#include "aerowrench/optimise/progress_line.hpp"
#include "aerowrench/optimise/parallel_restarts.hpp"
#include "aerowrench/optimise/restart_watcher.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

using namespace aerowrench::optimise;

namespace {

// A pipe whose read end gives back everything written so far.
struct Pipe {
  int fds[2] = {-1, -1};
  Pipe() {
    EXPECT_EQ(pipe(fds), 0);
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
  }
  ~Pipe() {
    close(fds[0]);
    close(fds[1]);
  }
  std::string read_all() const {
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;)
      text.append(buffer, static_cast<std::size_t>(n));
    return text;
  }
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

RestartRun converged_run(double objective) {
  RestartRun run;
  run.converged = true;
  run.objective = objective;
  return run;
}

}  // namespace

TEST(ProgressLine, TextNamesTheCountTheBestAndItsRestart) {
  EXPECT_EQ(progress_text("cond(F)", {12, 40, 3.310774, 7}, 4.23),
            "restart 12/40  best cond(F) 3.3108 (restart 7)  elapsed 4.2 s");
  EXPECT_EQ(progress_text("hover power sum u^1.5", {0, 20, 0.0, -1}, 0.0),
            "restart 0/20  best hover power sum u^1.5 none  elapsed 0.0 s");
}

TEST(ProgressLine, RedrawsAtMostEveryTenthOfASecondAndFinishesWithANewline) {
  Pipe pipe;
  ProgressLine line("cond(F)", pipe.fds[1]);
  line.draw({1, 3, 5.0, 0});
  line.draw({2, 3, 4.0, 1});  // within 0.1 s of the first: not drawn
  EXPECT_EQ(count(pipe.read_all(), "\r"), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  line.draw({2, 3, 4.0, 1});
  line.finish({3, 3, 4.0, 1});  // drawn whatever the time
  const std::string rest = pipe.read_all();
  EXPECT_EQ(count(rest, "\r"), 2);
  EXPECT_EQ(rest.substr(rest.rfind('\r') + 1, 36), "restart 3/3  best cond(F) 4 (restart");
  EXPECT_EQ(rest.back(), '\n');
  line.draw({3, 3, 4.0, 1});
  line.finish({3, 3, 4.0, 1});
  EXPECT_EQ(pipe.read_all(), "");
}

TEST(ProgressLine, AShorterLineCoversTheLongerOneBeforeIt) {
  Pipe pipe;
  ProgressLine line("cond(F)", pipe.fds[1]);
  line.draw({1, 10, 12345.678, 9});
  const std::size_t first = pipe.read_all().size();
  line.finish({10, 10, 2.0, 3});
  EXPECT_EQ(pipe.read_all().size(), first + 1);  // padded to the same width, then the newline
}

TEST(ProgressLine, ALineDrawnButNotFinishedIsEndedWhenItGoes) {
  Pipe pipe;
  { ProgressLine("cond(F)", pipe.fds[1]).draw({0, 2, 0.0, -1}); }
  EXPECT_EQ(pipe.read_all().back(), '\n');
  { ProgressLine unused("cond(F)", pipe.fds[1]); }
  EXPECT_EQ(pipe.read_all(), "");
}

TEST(RestartWatcher, TallyCountsPublishedRunsAndTheBestConvergedOne) {
  RestartTable table(4);
  table.publish(2, converged_run(3.0));
  RestartRun failed = converged_run(1.0);
  failed.converged = false;
  table.publish(0, failed);
  table.publish(3, converged_run(3.0));  // a tie keeps the lower restart
  const RestartTally tally = tally_restarts(table);
  EXPECT_EQ(tally.done, 3);
  EXPECT_EQ(tally.total, 4);
  EXPECT_EQ(tally.best, 3.0);
  EXPECT_EQ(tally.best_restart, 2);
}

TEST(RestartWatcher, ForkedRestartsAreCountedByTheCallersThreadOnly) {
  Pipe pipe;
  ProgressLine line("cond(F)", pipe.fds[1]);
  const auto runs = map_restarts(
      6, 2,
      [](int k, auto) {
        std::this_thread::sleep_for(std::chrono::milliseconds(60));
        return converged_run(10.0 - k);
      },
      &line);
  ASSERT_EQ(runs.size(), 6u);
  const std::string drawn = pipe.read_all();
  EXPECT_GE(count(drawn, "\rrestart "), 1);
  EXPECT_EQ(count(drawn, "\r"), count(drawn, "\rrestart "));
  EXPECT_EQ(count(drawn, "/6  best"), count(drawn, "\r"));  // one writer, whole lines
  line.finish({6, 6, 5.0, 5});
  EXPECT_EQ(pipe.read_all().rfind("\rrestart 6/6  best cond(F) 5 (restart 5)", 0), 0u);
}
