// file_util.h: writing results atomically.
#ifndef CODI_HOST_FILE_UTIL_H_
#define CODI_HOST_FILE_UTIL_H_

#include <string>

namespace codi {

// Writes content to a temporary file beside path and renames it over path, so a reader sees
// the old file or the whole new one, never a part. Throws std::runtime_error naming the path.
void WriteFileAtomic(const std::string& path, const std::string& content);

// A temporary name beside path for a file that is renamed to path when complete.
std::string TempPathFor(const std::string& path);

}  // namespace codi

#endif  // CODI_HOST_FILE_UTIL_H_
