#include "format/text_format.h"

#include <sstream>

#include "common/files.h"
#include "common/tokenizer.h"

namespace codi {
namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Exactly `digits` hex digits with a value <= max.
unsigned ParseHex(const Tokenizer& ts, const Token& t, int digits, unsigned max, const char* what) {
  bool ok = !t.quoted && static_cast<int>(t.text.size()) == digits;
  unsigned v = 0;
  for (char c : t.text) {
    int d = HexDigit(c);
    ok = ok && d >= 0;
    v = v * 16 + static_cast<unsigned>(d < 0 ? 0 : d);
  }
  if (!ok || v > max) {
    ts.Fail(t.line, std::string("expected ") + what + ", found '" + t.text.substr(0, 40) + "'");
  }
  return v;
}

int ParseInt(const Tokenizer& ts, const Token& t, int lo, int hi, const char* what) {
  return static_cast<int>(ts.Integer(t, lo, hi, what));
}

// The header line "<magic> 1" and the line "size X Y Z".
Size ParseHeader(Tokenizer& ts, const std::string& magic) {
  const Token& m = ts.Next("'" + magic + " 1'");
  if (m.text != magic || m.quoted) {
    ts.Fail(m.line, "expected '" + magic + " 1', found '" + m.text.substr(0, 40) + "'");
  }
  const Token& ver = ts.Next("the format version 1");
  if (ver.line != m.line || ver.text != "1") {
    ts.Fail(ver.line, "expected format version 1 after '" + magic + "', found '" +
                          ver.text.substr(0, 40) + "'");
  }
  if (ts.MoreOnLine(m.line)) ts.Fail(m.line, "expected end of line after '" + magic + " 1'");
  const Token& s = ts.Next("'size X Y Z'");
  if (s.text != "size")
    ts.Fail(s.line, "expected 'size X Y Z', found '" + s.text.substr(0, 40) + "'");
  Size size;
  int* dims[3] = {&size.x, &size.y, &size.z};
  for (int* d : dims) {
    if (!ts.MoreOnLine(s.line)) ts.Fail(s.line, "expected 'size X Y Z' with three sizes");
    *d = ParseInt(ts, ts.Next("a size"), 1, kMaxDim, "a size");
  }
  if (ts.MoreOnLine(s.line)) ts.Fail(s.line, "expected end of line after 'size X Y Z'");
  return size;
}

template <typename T>
std::vector<T> ParseHexCells(Tokenizer& ts, const Size& size, int digits, unsigned max,
                             const char* what, const char* plural) {
  std::vector<T> out;
  const std::size_t n = static_cast<std::size_t>(size.cells());
  out.reserve(n);
  while (!ts.done()) {
    const Token& t = ts.Next(what);
    if (out.size() == n) {
      ts.Fail(t.line, "expected end of file after " + std::to_string(n) + " " + plural +
                          ", found '" + t.text.substr(0, 40) + "'");
    }
    out.push_back(static_cast<T>(ParseHex(ts, t, digits, max, what)));
  }
  if (out.size() != n) {
    ts.Fail(ts.last_line(), "expected " + std::to_string(n) + " " + plural + " for size " +
                                size.str() + ", found " + std::to_string(out.size()));
  }
  return out;
}

std::string FormatCells(const Size& size, const char* magic, int digits,
                        const std::vector<unsigned>& values) {
  static const char kHex[] = "0123456789abcdef";
  std::string out = std::string(magic) + " 1\nsize " + std::to_string(size.x) + " " +
                    std::to_string(size.y) + " " + std::to_string(size.z) + "\n";
  out.reserve(out.size() + values.size() * static_cast<std::size_t>(digits + 1));
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int d = digits - 1; d >= 0; --d) out += kHex[(values[i] >> (4 * d)) & 15];
    bool row_end = (i + 1) % static_cast<std::size_t>(size.x) == 0;
    out += row_end ? '\n' : ' ';
  }
  return out;
}

}  // namespace

Genome ParseGenome(const std::string& text, const std::string& name) {
  Tokenizer ts(text, name);
  Genome g;
  g.size = ParseHeader(ts, "codi-genome");
  g.genes = ParseHexCells<std::uint8_t>(ts, g.size, 2, 0xff, "a gene (two hex digits)", "genes");
  return g;
}

StateDump ParseStateDump(const std::string& text, const std::string& name) {
  Tokenizer ts(text, name);
  StateDump d;
  d.size = ParseHeader(ts, "codi-state");
  d.cells = ParseHexCells<CellWord>(ts, d.size, 3, 0x3ff,
                                    "a cell word (three hex digits, 000..3ff)", "cell words");
  return d;
}

InjectSchedule ParseInjectSchedule(const std::string& text, const std::string& name) {
  Tokenizer ts(text, name);
  InjectSchedule s;
  s.size = ParseHeader(ts, "codi-inject");
  const int n = s.size.cells();
  while (!ts.done()) {
    const Token& st = ts.Next("a step");
    int step = ParseInt(ts, st, 0, 999999999, "a signaling step");
    if (!ts.MoreOnLine(st.line)) {
      ts.Fail(st.line, "expected '<step> <cell index> [<cell index> ...]': no cell after step " +
                           std::to_string(step));
    }
    std::vector<int>& cells = s.steps[step];
    while (ts.MoreOnLine(st.line)) {
      cells.push_back(ParseInt(ts, ts.Next("a cell index"), 0, n - 1, "a cell index"));
    }
  }
  return s;
}

ClampList ParseClampList(const std::string& text, const std::string& name) {
  Tokenizer ts(text, name);
  ClampList c;
  c.size = ParseHeader(ts, "codi-clamp");
  const int n = c.size.cells();
  while (!ts.done())
    c.cells.push_back(ParseInt(ts, ts.Next("a cell index"), 0, n - 1, "a cell index"));
  return c;
}

std::string FormatGenome(const Genome& genome) {
  return FormatCells(genome.size, "codi-genome", 2,
                     std::vector<unsigned>(genome.genes.begin(), genome.genes.end()));
}

std::string FormatStateDump(const StateDump& dump) {
  return FormatCells(dump.size, "codi-state", 3,
                     std::vector<unsigned>(dump.cells.begin(), dump.cells.end()));
}

std::string FormatInjectSchedule(const InjectSchedule& schedule) {
  std::ostringstream out;
  out << "codi-inject 1\nsize " << schedule.size.x << " " << schedule.size.y << " "
      << schedule.size.z << "\n";
  for (const auto& [step, cells] : schedule.steps) {
    if (cells.empty()) continue;
    out << step;
    for (int c : cells) out << " " << c;
    out << "\n";
  }
  return out.str();
}

std::string FormatClampList(const ClampList& clamp) {
  std::ostringstream out;
  out << "codi-clamp 1\nsize " << clamp.size.x << " " << clamp.size.y << " " << clamp.size.z
      << "\n";
  for (std::size_t k = 0; k < clamp.cells.size(); ++k) {
    out << clamp.cells[k] << (k + 1 == clamp.cells.size() || k % 16 == 15 ? "\n" : " ");
  }
  return out.str();
}

Genome ReadGenomeFile(const std::string& path) { return ParseGenome(ReadTextFile(path), path); }
StateDump ReadStateDumpFile(const std::string& path) {
  return ParseStateDump(ReadTextFile(path), path);
}
InjectSchedule ReadInjectFile(const std::string& path) {
  return ParseInjectSchedule(ReadTextFile(path), path);
}
ClampList ReadClampFile(const std::string& path) {
  return ParseClampList(ReadTextFile(path), path);
}

}  // namespace codi
