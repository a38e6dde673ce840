// The one updating line a multi-start draws on a terminal while its restarts run:
//   restart 12/40  best cond(F) 3.3108 (restart 7)  elapsed 4.2 s
// redrawn with \r at most every 0.1 s and ended by a newline. The caller decides whether to
// draw at all (stderr a terminal, no --no-progress); the line itself never checks.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace aerowrench::optimise {

// How far a multi-start is: `done` of `total` restarts ended; the least objective among them
// and its restart (0-based, as in the restart log), -1 while there is none.
struct RestartTally {
  int done = 0, total = 0;
  double best = 0.0;
  int best_restart = -1;
};

// The text of the line, without \r or newline; `objective` names what is minimised.
std::string progress_text(const std::string& objective, const RestartTally& tally,
                          double elapsed_s);

// Draws on file descriptor `fd`; draw() and finish() may be called from any thread.
class ProgressLine {
 public:
  explicit ProgressLine(std::string objective, int fd);
  // Ends a line that was drawn but not finished (an error message then starts on its own line).
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  // Redraws unless the last drawing is less than 0.1 s old.
  void draw(const RestartTally& tally);
  // Draws `tally` once more, whatever the time, and ends the line; later calls draw nothing.
  void finish(const RestartTally& tally);

 private:
  void write_line(const RestartTally& tally, bool last);
  std::string objective_;
  int fd_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false, finished_ = false;
  std::size_t width_ = 0;  // of the longest text drawn, so that a shorter one covers it
  std::mutex mutex_;
};

}  // namespace aerowrench::optimise
