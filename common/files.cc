#include "common/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/input_error.h"
#include "common/tokenizer.h"

namespace codi {

namespace {

std::string Why() { return std::strerror(errno); }

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(ShownPath(path) + ": " + what);
}

// Writes all of data to fd; false (errno set) on failure.
bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string ParentOf(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// What a path names once its symlinks are followed (at most 40 of them).
struct Target {
  std::string path;
  bool exists = false;
  struct stat st {};
};

Target Follow(const std::string& path) {
  Target t;
  t.path = path;
  for (int hops = 0;; ++hops) {
    if (::lstat(t.path.c_str(), &t.st) != 0) {
      if (errno != ENOENT) Fail(path, "cannot examine: " + Why());
      return t;
    }
    if (!S_ISLNK(t.st.st_mode)) {
      t.exists = true;
      return t;
    }
    if (hops == 40) Fail(path, "too many levels of symbolic links");
    char buf[4096];
    const ssize_t n = ::readlink(t.path.c_str(), buf, sizeof buf);
    if (n <= 0 || static_cast<std::size_t>(n) >= sizeof buf) {
      Fail(path, "cannot read the symbolic link " + ShownPath(t.path));
    }
    const std::string link(buf, static_cast<std::size_t>(n));
    t.path = link[0] == '/' ? link : ParentOf(t.path) + "/" + link;
  }
}

void CheckWritableFolder(const std::string& path, const std::string& folder) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) Fail(path, "folder " + ShownPath(folder) + ": " + Why());
  if (!S_ISDIR(st.st_mode)) Fail(path, ShownPath(folder) + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0) {
    Fail(path, "folder " + ShownPath(folder) + " is not writable: " + Why());
  }
}

}  // namespace

std::string ShownPath(const std::string& path) {
  std::string out;
  for (char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c < 0x20 || c == 0x7f) {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string ReadTextFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer before it is refused.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw InputError(ShownPath(path) + ": cannot open: " + Why());
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string why = Why();
    ::close(fd);
    throw InputError(ShownPath(path) + ": cannot examine: " + why);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    const char* what = S_ISDIR(st.st_mode)    ? "is a folder, not a file"
                       : S_ISFIFO(st.st_mode) ? "is a FIFO, not a regular file"
                                              : "is not a regular file";
    throw InputError(ShownPath(path) + ": " + what);
  }
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = Why();
      ::close(fd);
      throw InputError(ShownPath(path) + ": read error: " + why);
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > kMaxInputBytes) {
      ::close(fd);
      throw InputError(ShownPath(path) + ": larger than " + std::to_string(kMaxInputBytes >> 20) +
                       " MiB, the most any input file may hold");
    }
  }
  ::close(fd);
  return out;
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty()) throw std::runtime_error("an output path is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // Not a regular file: what the path names (through any links, /dev/stdout included) is
    // written in place, or refused.
    if (S_ISDIR(st.st_mode)) Fail(path, "is a folder, not a file");
    if (S_ISCHR(st.st_mode)) {
      hold_fd_ = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    } else if (S_ISFIFO(st.st_mode)) {
      // Without a reader, opening a FIFO for writing would wait for ever: refuse it instead.
      hold_fd_ = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
      if (hold_fd_ < 0 && errno == ENXIO) Fail(path, "a FIFO with no reader");
      if (hold_fd_ >= 0) ::fcntl(hold_fd_, F_SETFL, ::fcntl(hold_fd_, F_GETFL) & ~O_NONBLOCK);
    } else {
      Fail(path, "is not a regular file, a character device or a FIFO");
    }
    if (hold_fd_ < 0) Fail(path, "cannot write: " + Why());
    in_place_ = true;
    target_ = write_path_ = path;
    return;
  }
  // A regular file or a missing one (perhaps behind a dangling link): its temporary file goes
  // beside the file the links lead to, so that the rename replaces that file, not a link.
  const Target t = Follow(path);
  if (t.exists && !S_ISREG(t.st.st_mode)) Fail(path, "changed while it was examined");
  target_ = t.path;
  CheckWritableFolder(path, ParentOf(target_));
  write_path_ = TempPathFor(target_);
}

std::string OutputFile::target_key() const {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(target_, ec);
  return ec ? target_ : abs.lexically_normal().string();
}

OutputFile::~OutputFile() {
  if (!committed_) Discard();
}

void OutputFile::Discard() {
  if (stream_) std::fclose(stream_);
  stream_ = nullptr;
  if (!in_place_ && !write_path_.empty()) std::remove(write_path_.c_str());
  if (hold_fd_ >= 0) ::close(hold_fd_);
  hold_fd_ = -1;
}

void OutputFile::Write(const std::string& content) {
  if (in_place_) {
    if (!WriteAll(hold_fd_, content.data(), content.size())) Fail(path_, "cannot write: " + Why());
    return;
  }
  // A fresh file: whatever an earlier process left under the temporary name (a link even) is
  // removed, not written through.
  std::remove(write_path_.c_str());
  const int fd =
      ::open(write_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) Fail(path_, "cannot write: " + Why());
  bool ok = WriteAll(fd, content.data(), content.size());
  ok = ok && ::fsync(fd) == 0;
  std::string why = ok ? "" : Why();
  if (::close(fd) != 0 && ok) {
    ok = false;
    why = Why();
  }
  if (!ok) {
    std::remove(write_path_.c_str());
    Fail(path_, "cannot write: " + why);
  }
}

std::FILE* OutputFile::Open() {
  if (stream_) return stream_;
  if (in_place_) {
    const int fd = ::fcntl(hold_fd_, F_DUPFD_CLOEXEC, 3);
    if (fd >= 0) stream_ = ::fdopen(fd, "wb");
    if (!stream_ && fd >= 0) ::close(fd);
  } else {
    std::remove(write_path_.c_str());
    const int fd =
        ::open(write_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) stream_ = ::fdopen(fd, "wb");
    if (!stream_ && fd >= 0) ::close(fd);
  }
  if (!stream_) Fail(path_, "cannot write: " + Why());
  return stream_;
}

void OutputFile::Finish() {
  if (finished_) return;
  if (stream_) {
    errno = 0;
    bool ok = std::fflush(stream_) == 0 && std::ferror(stream_) == 0;
    std::string why = ok ? "" : (errno != 0 ? Why() : "write error");
    if (ok && !in_place_ && ::fsync(::fileno(stream_)) != 0) {
      ok = false;
      why = Why();
    }
    const bool closed = std::fclose(stream_) == 0;
    if (ok && !closed) why = Why();
    stream_ = nullptr;
    if (!ok || !closed) {
      Discard();
      Fail(path_, "cannot write: " + why);
    }
  }
  finished_ = true;
}

void OutputFile::Commit() {
  Finish();
  if (committed_) return;
  if (!in_place_ && std::rename(write_path_.c_str(), target_.c_str()) != 0) {
    const std::string why = Why();
    Discard();
    Fail(path_, "cannot write: " + why);
  }
  const int fd = hold_fd_;
  hold_fd_ = -1;
  committed_ = true;
  if (fd >= 0 && ::close(fd) != 0) Fail(path_, "cannot write: " + Why());
}

void CheckOutputFile(const std::string& path) { OutputFile check(path); }

void WriteFileAtomic(const std::string& path, const std::string& content) {
  OutputFile out(path);
  out.Write(content);
  out.Commit();
}

OutputFile& OutputSet::Reserve(const std::string& path) {
  for (auto& f : files_) {
    if (f->path() == path) return *f;
  }
  auto file = std::make_unique<OutputFile>(path);
  for (auto& f : files_) {
    if (!f->in_place() && f->target_key() == file->target_key()) {
      throw std::runtime_error(ShownPath(path) + ": the same file as " + ShownPath(f->path()));
    }
  }
  files_.push_back(std::move(file));
  return *files_.back();
}

void OutputSet::Add(const std::string& path, const std::string& content) {
  Reserve(path).Write(content);
}

void OutputSet::Commit() {
  // Every file written out and synced first, so that a failure still publishes none.
  for (auto& f : files_) f->Finish();
  for (auto& f : files_) f->Commit();
}

void CheckOutputDir(const std::string& dir) {
  if (dir.empty()) throw std::runtime_error("an output folder is empty");
  // The nearest part of the path that exists must be a writable folder.
  std::filesystem::path p(dir);
  for (;;) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) Fail(dir, ShownPath(p.string()) + " is not a folder");
      if (::access(p.c_str(), W_OK) != 0) {
        Fail(dir, "folder " + ShownPath(p.string()) + " is not writable: " + Why());
      }
      return;
    }
    if (errno != ENOENT && errno != ENOTDIR) {
      Fail(dir, "cannot examine " + ShownPath(p.string()) + ": " + Why());
    }
    const std::filesystem::path parent = p.parent_path();
    if (parent.empty() || parent == p) return;  // a relative path: the current folder
    p = parent;
  }
}

void MakeOutputDir(const std::string& dir) {
  CheckOutputDir(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) Fail(dir, "cannot make the folder: " + ec.message());
}

DirLock::DirLock(const std::string& dir) {
  const std::string path = dir + "/codi.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) Fail(dir, "cannot open its lock file: " + Why());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string why = errno == EWOULDBLOCK ? "" : Why();
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (!why.empty()) Fail(dir, "cannot lock: " + why);
    std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    Fail(dir, "in use by another codi" + (pid.empty() ? std::string() : " (pid " + pid + ")"));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    ::close(fd_);
    fd_ = -1;
    Fail(dir, "cannot write its lock file: " + Why());
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);
}

std::string TempPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

int RemoveStaleTemps(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at + 5 == name.size()) continue;
    bool digits = true;
    for (std::size_t k = at + 5; k < name.size(); ++k)
      digits = digits && name[k] >= '0' && name[k] <= '9';
    if (digits && entry.is_regular_file(ec) && std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

std::uint64_t Fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const unsigned char* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  return h;
}

std::string Digest(const std::string& text) {
  std::uint64_t h = Fnv1a(text.data(), text.size());
  static const char hex[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int k = 15; k >= 0; --k, h >>= 4) out[static_cast<std::size_t>(k)] = hex[h & 15];
  return out;
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace codi
