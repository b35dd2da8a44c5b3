// files.h: reading input files whole and writing results atomically, never through anything
// but what the path names: a regular file is replaced whole (through a symlink, the file it
// names), a character device or a FIFO is written in place, anything else is refused.
#ifndef CODI_COMMON_FILES_H_
#define CODI_COMMON_FILES_H_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace codi {

// The whole file. A missing or unreadable file, anything but a regular file (a FIFO would
// block, a device need not end), or one larger than kMaxInputBytes (tokenizer.h), throws
// InputError naming it.
std::string ReadTextFile(const std::string& path);

// A path as printed in a message: bytes below 0x20, 0x7f and '\' escaped (\n, \t, \xHH), so
// that a message stays one line.
std::string ShownPath(const std::string& path);

// One output file of a command. The constructor follows the path's symlinks to what it names
// and checks, before any work, that it can be written: a regular file or a missing one in a
// writable folder (written to a temporary file beside it and renamed over it by Commit), or a
// character device or a FIFO with a reader (written in place). A folder, a socket, a block
// device, a FIFO with no reader, a missing or unwritable folder throw std::runtime_error
// "PATH: ..." (one line). Without Commit, the destructor removes what was written.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }  // as given
  // Where a writer of its own (Graphviz, Verilator's trace) writes: the temporary file, or the
  // device or FIFO itself.
  const std::string& write_path() const { return write_path_; }
  bool in_place() const { return in_place_; }
  // The whole content, written to write_path() (errors: "PATH: cannot write: WHY").
  void Write(const std::string& content);
  // A stream open on write_path() for writing as results come; Commit closes it.
  std::FILE* Open();
  // Flushes, syncs and closes the stream (if open); throws "PATH: cannot write: WHY" (the
  // temporary file removed).
  void Finish();
  // Finish, then renames the temporary file over the target (same errors).
  void Commit();
  // The file a rename would replace, as an absolute path (to tell two outputs apart).
  std::string target_key() const;

 private:
  void Discard();

  std::string path_, target_, write_path_;
  bool in_place_ = false, finished_ = false, committed_ = false;
  int hold_fd_ = -1;  // a FIFO's or device's descriptor, held from the check to Commit
  std::FILE* stream_ = nullptr;
};

// Checks, before any work, that path can be written (as OutputFile does), writing nothing.
void CheckOutputFile(const std::string& path);

// Writes content to path as an OutputFile: the old file or the whole new one, never a part.
void WriteFileAtomic(const std::string& path, const std::string& content);

// Several outputs that appear together or not at all: each is written to its temporary file as
// it comes (Add), and Commit renames them all; without Commit, or when a write fails, the
// destructor removes every temporary file, so a failed command leaves no result.
class OutputSet {
 public:
  // Checks path (as OutputFile does) without writing: call for every output before the work.
  OutputFile& Reserve(const std::string& path);
  // Writes content to the output reserved for path (reserving it if needed).
  void Add(const std::string& path, const std::string& content);
  void Commit();

 private:
  std::vector<std::unique_ptr<OutputFile>> files_;
};

// Checks, before any work, that dir is a folder that can be written, or can be made: throws
// std::runtime_error "DIR: ..." naming the part of the path that is not a folder or not
// writable.
void CheckOutputDir(const std::string& dir);
// CheckOutputDir, then makes the folder and any missing parents (errors as above).
void MakeOutputDir(const std::string& dir);

// A lock on a run's folder, held while the object lives (flock on DIR/codi.lock, which records
// the owner's pid). Throws std::runtime_error "DIR: in use by another codi (pid N)" when another
// process holds it.
class DirLock {
 public:
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// A temporary name beside path for a file that is renamed to path when complete:
// "PATH.tmp.PID".
std::string TempPathFor(const std::string& path);

// Removes the temporary files that writers killed before their rename left in dir
// ("*.tmp.<digits>"); returns how many it removed.
int RemoveStaleTemps(const std::string& dir);

// The 64-bit FNV-1a hash of n bytes, continued from h (the hash so far; the default starts one).
std::uint64_t Fnv1a(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ull);
// Fnv1a of text, as 16 hex digits: a digest that tells two contents apart.
std::string Digest(const std::string& text);

// True when a and b name the same file (the same device and inode), through links of any
// kind; false when either cannot be read.
bool SameFile(const std::string& a, const std::string& b);

}  // namespace codi

#endif  // CODI_COMMON_FILES_H_
