#include "aerowrench/optimise/progress_line.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace aerowrench::optimise {

namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

// All of `text` to `fd`; a terminal that refuses it only loses the line.
void write_all(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string progress_text(const std::string& objective, const RestartTally& tally,
                          double elapsed_s) {
  char text[256];
  if (tally.best_restart >= 0)
    std::snprintf(text, sizeof text, "restart %d/%d  best %s %.5g (restart %d)  elapsed %.1f s",
                  tally.done, tally.total, objective.c_str(), tally.best, tally.best_restart,
                  elapsed_s);
  else
    std::snprintf(text, sizeof text, "restart %d/%d  best %s none  elapsed %.1f s", tally.done,
                  tally.total, objective.c_str(), elapsed_s);
  return text;
}

ProgressLine::ProgressLine(std::string objective, int fd)
    : objective_(std::move(objective)), fd_(fd), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  if (drawn_ && !finished_) write_all(fd_, "\n");
}

void ProgressLine::draw(const RestartTally& tally) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || (drawn_ && std::chrono::steady_clock::now() - last_ < kRedrawInterval)) return;
  write_line(tally, false);
}

void ProgressLine::finish(const RestartTally& tally) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  write_line(tally, true);
  finished_ = true;
}

void ProgressLine::write_line(const RestartTally& tally, bool last) {
  last_ = std::chrono::steady_clock::now();
  drawn_ = true;
  std::string text =
      progress_text(objective_, tally, std::chrono::duration<double>(last_ - start_).count());
  if (text.size() < width_) text.append(width_ - text.size(), ' ');
  width_ = text.size();
  write_all(fd_, "\r" + text + (last ? "\n" : ""));
}

}  // namespace aerowrench::optimise
