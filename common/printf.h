// printf.h: printf-style formatting into a std::string of whatever length the values need.
#ifndef CODI_COMMON_PRINTF_H_
#define CODI_COMMON_PRINTF_H_

#include <string>

namespace codi {

std::string Printf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace codi

#endif  // CODI_COMMON_PRINTF_H_
