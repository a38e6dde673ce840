#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace aerowrench::cosim {

ProgressBar::ProgressBar(double start, double stop, bool enabled)
    : start_(start), stop_(stop), enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fputc('\n', stderr);
}

void ProgressBar::update(double time) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100) && time < stop_) return;
  last_ = now;
  draw(time);
}

void ProgressBar::draw(double time) {
  constexpr int kWidth = 40;
  const double fraction = std::clamp((time - start_) / (stop_ - start_), 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r[%s] %5.1f %%  t = %.4f s", bar, 100.0 * fraction, time);
  std::fflush(stderr);
}

}  // namespace aerowrench::cosim
