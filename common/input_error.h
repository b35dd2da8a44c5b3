// input_error.h: the one error type for bad input (files and values a user gives). Its message
// is one line: "FILE:LINE: what was expected" for files, "--flag: ..." for flags.
#ifndef CODI_COMMON_INPUT_ERROR_H_
#define CODI_COMMON_INPUT_ERROR_H_

#include <stdexcept>

namespace codi {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace codi

#endif  // CODI_COMMON_INPUT_ERROR_H_
