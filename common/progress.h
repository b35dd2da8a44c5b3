// progress.h: a progress line on standard error for a long loop of known length: nothing for
// the first two seconds, then (on a terminal) one line rewritten in place, or (otherwise) a
// line every ten seconds; each says how far the loop is and how long is left.
#ifndef CODI_COMMON_PROGRESS_H_
#define CODI_COMMON_PROGRESS_H_

#include <chrono>
#include <string>

namespace codi {

class Progress {
 public:
  // name: the line's prefix ("codi run"); total: the loop's length (what Update counts to);
  // delay: seconds before the first line; every: seconds between lines off a terminal.
  Progress(std::string name, long total, std::string unit = "steps", double delay = 2,
           double every = 10);
  // done of total finished.
  void Update(long done);
  // Clears the line on a terminal, if one was printed.
  void Done();

 private:
  std::string name_, unit_;
  long total_;
  double delay_, every_;
  bool tty_;
  bool shown_ = false;
  long calls_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace codi

#endif  // CODI_COMMON_PROGRESS_H_
