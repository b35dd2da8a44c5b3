// The tokenizer every text reader uses, and the file helpers.
#include "common/tokenizer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/files.h"

namespace codi {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    Tokenizer t(text, "f");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Tokenizer, LinesCommentsAndQuotes) {
  const Tokenizer t("a b # c\n\n  \"x y\" \"q\\\"\\\\\"\t3\n#only\nlast", "f");
  ASSERT_EQ(t.lines().size(), 3u);
  EXPECT_EQ(t.lines()[0].number, 1);
  EXPECT_EQ(t.lines()[0].tokens.size(), 2u);
  EXPECT_EQ(t.lines()[1].number, 3);
  EXPECT_EQ(t.lines()[1].tokens[0].text, "x y");
  EXPECT_TRUE(t.lines()[1].tokens[0].quoted);
  EXPECT_EQ(t.lines()[1].tokens[1].text, "q\"\\");
  EXPECT_EQ(t.lines()[1].tokens[2].text, "3");
  EXPECT_FALSE(t.lines()[1].tokens[2].quoted);
  EXPECT_EQ(t.lines()[2].number, 5);
  EXPECT_EQ(t.last_line(), 5);
  EXPECT_EQ(Tokenizer("a\n\n# c\n", "f").last_line(), 1);
}

TEST(Tokenizer, ControlBytesAndBadQuotesAreErrors) {
  // A NUL byte once made the old tokenizer loop for ever.
  EXPECT_EQ(ErrorOf(std::string("codi-genome 1\nab\0cd\n", 20)),
            "f:2: expected text, found the control byte 0x00 (not a text file?)");
  EXPECT_EQ(ErrorOf(std::string("\x01", 1)),
            "f:1: expected text, found the control byte 0x01 (not a text file?)");
  EXPECT_EQ(ErrorOf("a \"open\nb"), "f:1: expected a closing '\"'");
  EXPECT_EQ(ErrorOf("\"a\\n\""), "f:1: expected \\\" or \\\\ after '\\' in a quoted token");
  EXPECT_EQ(ErrorOf("\"a\"b"), "f:1: expected a space after a quoted token");
  EXPECT_EQ(ErrorOf("a\r\nb\f\v c\n"), "");
}

TEST(Tokenizer, CursorCrossesLines) {
  Tokenizer t("a b\nc", "f");
  EXPECT_EQ(t.Next("x").text, "a");
  EXPECT_TRUE(t.MoreOnLine(1));
  EXPECT_EQ(t.Next("x").text, "b");
  EXPECT_FALSE(t.MoreOnLine(1));
  EXPECT_EQ(t.Next("x").text, "c");
  EXPECT_TRUE(t.done());
  try {
    t.Next("a thing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:2: unexpected end of file, expected a thing");
  }
}

TEST(Tokenizer, StrictNumbers) {
  const Tokenizer t("", "f");
  auto tok = [](const std::string& s) { return Token{s, 7, false}; };
  EXPECT_EQ(t.Integer(tok("42"), 0, 100, "n"), 42);
  EXPECT_EQ(t.Integer(tok("-3"), -5, 5, "n"), -3);
  for (const char* bad :
       {"", "+1", " 1", "1x", "0x10", "4294967298", "99999999999999999999999", "-"}) {
    EXPECT_THROW(t.Integer(tok(bad), 0, 1000, "n"), InputError) << bad;
  }
  try {
    t.Integer(tok("4294967298"), 2, 4096, "a population");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:7: expected a population (2..4096), found '4294967298'");
  }
  EXPECT_EQ(t.Unsigned(tok("18446744073709551615"), "s"), 18446744073709551615ull);
  EXPECT_THROW(t.Unsigned(tok("18446744073709551616"), "s"), InputError);
  EXPECT_THROW(t.Unsigned(tok("-1"), "s"), InputError);
  EXPECT_DOUBLE_EQ(t.Real(tok("2.5e-1"), 0, 1, "r"), 0.25);
  EXPECT_DOUBLE_EQ(t.Real(tok("-7"), -10, 0, "r"), -7);
  for (const char* bad : {"0x1f4", "inf", "nan", "1e308000", ".5", "5.", "1e", "1,5", "--1"}) {
    EXPECT_THROW(t.Real(tok(bad), -1e300, 1e300, "r"), InputError) << bad;
  }
  EXPECT_THROW(t.Real(tok("1e308"), 0, 1e9, "r"), InputError);
  EXPECT_THROW(t.Integer(Token{"5", 1, true}, 0, 9, "n"), InputError);  // quoted
}

TEST(Tokenizer, RealsAndQuotesRoundTrip) {
  for (double v : {0.1, 1.0 / 3, 1e-300, 123456789.125, -2.5, 0.0, 1e20}) {
    const Tokenizer t(FormatReal(v), "f");
    EXPECT_EQ(t.Real(t.lines()[0].tokens[0], -1e300, 1e300, "r"), v) << FormatReal(v);
  }
  const std::string odd = "a dir/with \"quotes\" and \\ slashes";
  const Tokenizer t(Quote(odd) + " next", "f");
  EXPECT_EQ(t.lines()[0].tokens[0].text, odd);
  EXPECT_EQ(t.lines()[0].tokens[1].text, "next");
}

TEST(Files, ReadMissingFolderAndStaleTemps) {
  EXPECT_THROW(ReadTextFile("/nonexistent/file"), InputError);
  const std::string dir = testing::TempDir() + "codi_files_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  EXPECT_THROW(ReadTextFile(dir), InputError);
  WriteFileAtomic(dir + "/a.txt", "hello");
  EXPECT_EQ(ReadTextFile(dir + "/a.txt"), "hello");
  std::ofstream(dir + "/a.txt.tmp.12345") << "partial";
  std::ofstream(dir + "/keep.tmp.x") << "not ours";
  EXPECT_EQ(RemoveStaleTemps(dir), 1);
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.txt.tmp.12345"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/keep.tmp.x"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.txt"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace codi
