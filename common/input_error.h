// input_error.h: the error types for bad input. Their messages are one line: "FILE:LINE: what
// was expected" for files, "--flag: ..." for flags.
#ifndef CODI_COMMON_INPUT_ERROR_H_
#define CODI_COMMON_INPUT_ERROR_H_

#include <stdexcept>

namespace codi {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A bad command line; main prints "codi CMD: error: WHAT" and exits with status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace codi

#endif  // CODI_COMMON_INPUT_ERROR_H_
