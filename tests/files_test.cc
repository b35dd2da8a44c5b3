// common/files and common/progress: what an output path may be, outputs that appear together
// or not at all, inputs that are not regular files, the run folder's lock, progress lines.
#include "common/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/input_error.h"
#include "common/progress.h"

namespace codi {
namespace {

std::string Scratch(const std::string& name) {
  static const std::string base = [] {
    char tmpl[] = "/tmp/codi-files-XXXXXX";
    return std::string(::mkdtemp(tmpl));
  }();
  const std::string dir = base + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool IsLink(const std::string& p) { return std::filesystem::is_symlink(p); }

TEST(OutputFile, ARegularFileIsReplacedWholeAndALinkKeepsPointingAtIt) {
  const std::string d = Scratch("link");
  std::ofstream(d + "/real") << "old";
  std::filesystem::create_symlink("real", d + "/link");
  WriteFileAtomic(d + "/link", "new");
  EXPECT_TRUE(IsLink(d + "/link"));
  EXPECT_EQ(Slurp(d + "/real"), "new");
  // A dangling link: the file it names is made.
  std::filesystem::create_symlink("made", d + "/dangling");
  WriteFileAtomic(d + "/dangling", "x");
  EXPECT_TRUE(IsLink(d + "/dangling"));
  EXPECT_EQ(Slurp(d + "/made"), "x");
  // No temporary file is left beside either.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(d)) files += e.exists() ? 1 : 0;
  EXPECT_EQ(files, 4);
}

TEST(OutputFile, ADeviceIsWrittenInPlaceAndAFolderOrASocketIsRefused) {
  const std::string d = Scratch("device");
  std::filesystem::create_symlink("/dev/null", d + "/null");
  WriteFileAtomic(d + "/null", "gone");
  EXPECT_TRUE(IsLink(d + "/null"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_NE(ErrorOf([&] { WriteFileAtomic("/dev/full", "x"); }).find("No space left on device"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { OutputFile f(d); }).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { OutputFile f(d + "/no/such/x"); }).find("no/such"), std::string::npos);
  // Links that loop.
  std::filesystem::create_symlink("b", d + "/a");
  std::filesystem::create_symlink("a", d + "/b");
  EXPECT_NE(ErrorOf([&] { OutputFile f(d + "/a"); }).find("too many levels"), std::string::npos);
}

TEST(OutputFile, AFifoWithoutAReaderIsRefusedAtOnce) {
  const std::string d = Scratch("fifo");
  ASSERT_EQ(::mkfifo((d + "/f").c_str(), 0644), 0);
  EXPECT_NE(ErrorOf([&] { OutputFile f(d + "/f"); }).find("a FIFO with no reader"),
            std::string::npos);
  struct stat st {};
  ASSERT_EQ(::lstat((d + "/f").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(OutputSet, NothingAppearsUnlessEveryOutputIsCommitted) {
  const std::string d = Scratch("set");
  {
    OutputSet outs;
    outs.Add(d + "/a", "a");
    outs.Add(d + "/b", "b");
  }  // not committed
  EXPECT_FALSE(std::filesystem::exists(d + "/a"));
  EXPECT_TRUE(std::filesystem::is_empty(d));
  {
    OutputSet outs;
    outs.Reserve(d + "/a");
    std::FILE* f = outs.Reserve(d + "/c").Open();
    std::fputs("streamed", f);
    outs.Add(d + "/a", "a");
    outs.Commit();
  }
  EXPECT_EQ(Slurp(d + "/a"), "a");
  EXPECT_EQ(Slurp(d + "/c"), "streamed");
  // A bad output among good ones fails before anything is written.
  OutputSet outs;
  outs.Reserve(d + "/ok");
  EXPECT_THROW(outs.Reserve(d), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(d + "/ok"));
}

TEST(ReadTextFile, OnlyRegularFilesAreRead) {
  const std::string d = Scratch("read");
  ASSERT_EQ(::mkfifo((d + "/f").c_str(), 0644), 0);
  EXPECT_NE(ErrorOf([&] { ReadTextFile(d + "/f"); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadTextFile("/dev/zero"); }).find("not a regular file"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadTextFile(d); }).find("is a folder"), std::string::npos);
  EXPECT_THROW(ReadTextFile(d + "/missing"), InputError);
  std::ofstream(d + "/t") << "text";
  EXPECT_EQ(ReadTextFile(d + "/t"), "text");
}

TEST(ShownPath, ControlBytesAreEscapedSoAMessageStaysOneLine) {
  EXPECT_EQ(ShownPath("a\nb\tc\\d\x01"), "a\\nb\\tc\\\\d\\x01");
  EXPECT_EQ(ShownPath("plain/path.txt"), "plain/path.txt");
}

TEST(DirLock, ASecondHolderIsToldTheFirstOnesPid) {
  const std::string d = Scratch("lock");
  {
    DirLock first(d);
    const std::string err = ErrorOf([&] { DirLock second(d); });
    EXPECT_NE(err.find("in use by another codi (pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << err;
  }
  DirLock again(d);  // released with the first
}

TEST(CheckOutputDir, NamesThePartThatIsNotAFolder) {
  const std::string d = Scratch("dirs");
  std::ofstream(d + "/file") << "x";
  EXPECT_NE(ErrorOf([&] { CheckOutputDir(d + "/file/sub"); }).find("file is not a folder"),
            std::string::npos);
  CheckOutputDir(d + "/new/deeper");  // can be made
  MakeOutputDir(d + "/new/deeper");
  EXPECT_TRUE(std::filesystem::is_directory(d + "/new/deeper"));
}

TEST(SameFile, AHardLinkIsTheSameFile) {
  const std::string d = Scratch("same");
  std::ofstream(d + "/a") << "x";
  std::ofstream(d + "/c") << "x";
  std::filesystem::create_hard_link(d + "/a", d + "/b");
  EXPECT_TRUE(SameFile(d + "/a", d + "/b"));
  EXPECT_FALSE(SameFile(d + "/a", d + "/c"));
  EXPECT_NE(Digest("x"), Digest("y"));
  EXPECT_EQ(Digest(""), "cbf29ce484222325");
}

TEST(Progress, SaysHowFarALongLoopIsAfterTheDelay) {
  testing::internal::CaptureStderr();
  {
    Progress quiet("loop", 1000);  // two seconds before the first line
    for (long i = 1; i <= 1000; ++i) quiet.Update(i);
    quiet.Done();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  testing::internal::CaptureStderr();
  {
    Progress now("loop", 1000, "steps", 0, 0);
    for (long i = 1; i <= 1000; ++i) now.Update(i);
    now.Done();
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("loop: 1000 of 1000 steps (100 %), left 0:00:00"), std::string::npos) << err;
}

}  // namespace
}  // namespace codi
