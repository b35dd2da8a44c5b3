// Readers of the spec section 9 formats: round trips, and every kind of malformed file.
#include "format/text_format.h"

#include <gtest/gtest.h>

#include <string>

#include "format/random_genome.h"

namespace codi {
namespace {

std::string GenomeText(const std::string& body) { return "codi-genome 1\nsize 2 1 1\n" + body; }

// Expects parse to throw a FormatError whose message starts with "f.txt:LINE: " and contains
// the given words.
template <class F>
void ExpectError(F parse, int line, const std::string& words) {
  try {
    parse();
    FAIL() << "accepted; expected an error at line " << line;
  } catch (const FormatError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("f.txt:" + std::to_string(line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(GenomeFormat, RoundTripsAndAcceptsCommentsAndFreeLayout) {
  const Genome g = RandomGenome(Size{7, 3, 5}, 11, 0.2);
  const std::string text = FormatGenome(g);
  const Genome back = ParseGenome(text, "f.txt");
  EXPECT_EQ(back.size, g.size);
  EXPECT_EQ(back.genes, g.genes);
  const Genome c =
      ParseGenome("# a comment\ncodi-genome 1 # header\n\nsize 2 1 1\nfF\t0a # x\n", "f.txt");
  EXPECT_EQ(c.genes, (std::vector<std::uint8_t>{0xff, 0x0a}));
}

TEST(GenomeFormat, RejectsMalformedFiles) {
  auto genome = [](const std::string& t) { return [t] { ParseGenome(t, "f.txt"); }; };
  ExpectError(genome(""), 1, "codi-genome 1");
  ExpectError(genome("codi-state 1\nsize 1 1 1\n00\n"), 1, "codi-genome 1");
  ExpectError(genome("codi-genome 2\nsize 1 1 1\n00\n"), 1, "version 1");
  ExpectError(genome("codi-genome\nsize 1 1 1\n00\n"), 2, "version 1");
  ExpectError(genome("codi-genome 1 x\nsize 1 1 1\n00\n"), 1, "end of line");
  ExpectError(genome("codi-genome 1\nsise 1 1 1\n00\n"), 2, "size X Y Z");
  ExpectError(genome("codi-genome 1\nsize 1 1\n00\n"), 2, "three sizes");
  ExpectError(genome("codi-genome 1\nsize 0 1 1\n"), 2, "1..64");
  ExpectError(genome("codi-genome 1\nsize 65 1 1\n"), 2, "1..64");
  ExpectError(genome("codi-genome 1\nsize -1 1 1\n"), 2, "a size");
  ExpectError(genome("codi-genome 1\nsize x 1 1\n"), 2, "a size");
  ExpectError(genome("codi-genome 1\nsize 1 1 1 1\n00\n"), 2, "end of line");
  ExpectError(genome(GenomeText("00\n")), 3, "expected 2 genes");
  ExpectError(genome(GenomeText("00 01\n02\n")), 4, "end of file");
  ExpectError(genome(GenomeText("00 1\n")), 3, "'1'");
  ExpectError(genome(GenomeText("00 100\n")), 3, "'100'");
  ExpectError(genome(GenomeText("00 g0\n")), 3, "'g0'");
}

TEST(StateFormat, RoundTripsAndRejectsMalformedFiles) {
  StateDump d{Size{3, 1, 2}, {0x000, 0x3ff, 0x011, 0x2a5, 0x100, 0x001}};
  const StateDump back = ParseStateDump(FormatStateDump(d), "f.txt");
  EXPECT_EQ(back.cells, d.cells);
  auto state = [](const std::string& t) { return [t] { ParseStateDump(t, "f.txt"); }; };
  ExpectError(state("codi-genome 1\nsize 1 1 1\n000\n"), 1, "codi-state 1");
  ExpectError(state("codi-state 1\nsize 1 1 1\n400\n"), 3, "000..3ff");
  ExpectError(state("codi-state 1\nsize 1 1 1\n00\n"), 3, "'00'");
  ExpectError(state("codi-state 1\nsize 1 1 2\n000\n"), 3, "expected 2 cell words");
  ExpectError(state("codi-state 1\nsize 1 1 1\n000 000\n"), 3, "end of file");
}

TEST(InjectFormat, ParsesStepsAndRejectsMalformedFiles) {
  const InjectSchedule s =
      ParseInjectSchedule("codi-inject 1\nsize 2 2 1\n0 1 3\n5 0 # c\n0 2\n", "f.txt");
  EXPECT_EQ(s.size, (Size{2, 2, 1}));
  EXPECT_EQ(s.steps.at(0), (std::vector<int>{1, 3, 2}));
  EXPECT_EQ(s.steps.at(5), (std::vector<int>{0}));
  EXPECT_EQ(ParseInjectSchedule(FormatInjectSchedule(s), "f.txt").steps, s.steps);
  auto inject = [](const std::string& t) { return [t] { ParseInjectSchedule(t, "f.txt"); }; };
  const std::string head = "codi-inject 1\nsize 2 2 1\n";
  ExpectError(inject("codi-injekt 1\nsize 2 2 1\n"), 1, "codi-inject 1");
  ExpectError(inject(head + "0 4\n"), 3, "cell index (0..3)");
  ExpectError(inject(head + "0 -1\n"), 3, "cell index");
  ExpectError(inject(head + "-2 1\n"), 3, "signaling step");
  ExpectError(inject(head + "x 1\n"), 3, "signaling step");
  ExpectError(inject(head + "0 1\n7\n"), 4, "no cell after step 7");
  ExpectError(inject(head + "0 1.5\n"), 3, "'1.5'");
}

TEST(Files, MissingFileIsNamed) {
  try {
    ReadGenomeFile("/nonexistent/g.genome");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/g.genome: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace codi
