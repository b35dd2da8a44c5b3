// files.h: reading input files whole and writing results atomically.
#ifndef CODI_COMMON_FILES_H_
#define CODI_COMMON_FILES_H_

#include <string>

namespace codi {

// The whole file. A missing or unreadable file, or one larger than kMaxInputBytes
// (tokenizer.h), throws InputError naming it.
std::string ReadTextFile(const std::string& path);

// Writes content to a temporary file beside path and renames it over path, so a reader sees
// the old file or the whole new one, never a part. Throws std::runtime_error naming the path.
void WriteFileAtomic(const std::string& path, const std::string& content);

// A temporary name beside path for a file that is renamed to path when complete:
// "PATH.tmp.PID".
std::string TempPathFor(const std::string& path);

// Removes the temporary files that writers killed before their rename left in dir
// ("*.tmp.<digits>"); returns how many it removed.
int RemoveStaleTemps(const std::string& dir);

}  // namespace codi

#endif  // CODI_COMMON_FILES_H_
