// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>

namespace aerowrench::cosim {

class ProgressBar {
 public:
  ProgressBar(double start, double stop, bool enabled);
  ~ProgressBar();
  void update(double time);  // redraws at most 10 times a second

 private:
  void draw(double time);
  double start_, stop_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace aerowrench::cosim
