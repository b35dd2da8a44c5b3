#include "common/progress.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace codi {

Progress::Progress(std::string name, long total, std::string unit, double delay, double every)
    : name_(std::move(name)),
      unit_(std::move(unit)),
      total_(total),
      delay_(delay),
      every_(every),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::Update(long done) {
  // The clock read once every 64 calls keeps the cost out of tight loops.
  if ((++calls_ & 63) != 0 && done != total_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (total_ <= 0 || since_start < delay_) return;
  if (shown_ && since_last < (tty_ ? 0.2 : every_)) return;
  last_ = now;
  const double left =
      done > 0 ? since_start * static_cast<double>(total_ - done) / static_cast<double>(done) : 0;
  const long s = static_cast<long>(left + 0.5);
  std::fprintf(stderr, "%s%s: %ld of %ld %s (%.0f %%), left %ld:%02ld:%02ld%s", tty_ ? "\r" : "",
               name_.c_str(), done, total_, unit_.c_str(),
               100.0 * static_cast<double>(done) / static_cast<double>(total_), s / 3600,
               (s / 60) % 60, s % 60, tty_ ? "\x1b[K" : "\n");
  std::fflush(stderr);
  shown_ = true;
}

void Progress::Done() {
  if (shown_ && tty_) std::fputs("\r\x1b[K", stderr);
  shown_ = false;
}

}  // namespace codi
