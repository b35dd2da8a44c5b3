// Every file under tests/regressions/<target>/ (inputs that once crashed, hung or were wrongly
// accepted) and every seed of the fuzzers, through its fuzz target: each must be rejected
// cleanly or accepted with its round trip intact. Under the sanitizer build this is where a
// fixed finding would show again.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/files.h"
#include "tests/fuzz/fuzz_targets.h"

namespace codi {
namespace {

namespace fs = std::filesystem;

int RunFolder(const FuzzTarget& t, const fs::path& dir) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string bytes = ReadTextFile(e.path().string());
    SCOPED_TRACE(e.path().string());
    t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  return n;
}

TEST(Regressions, EveryFileOfEveryTargetPasses) {
  const fs::path root = CODI_SOURCE_DIR;
  int regressions = 0;
  for (const FuzzTarget& t : FuzzTargets()) {
    regressions += RunFolder(t, root / "tests/regressions" / t.name);
    EXPECT_GT(RunFolder(t, root / "tests/fuzz/seeds" / t.name), 0) << t.name << " has no seeds";
  }
  EXPECT_GT(regressions, 10);
  EXPECT_GT(RunFolder(FuzzTargets()[3], root / "worlds"), 4);
}

}  // namespace
}  // namespace codi
