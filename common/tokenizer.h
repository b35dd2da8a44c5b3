// tokenizer.h: the one tokenizer of the project's line-based text files (genome, state dump,
// inject schedule, world, params, checkpoint). '#' starts a comment to the end of the line;
// tokens are separated by spaces, tabs, CR, FF and VT; a token in double quotes may hold any of
// these, with \" and \\ as escapes. A NUL or other control byte, an unterminated quote or a file
// over kMaxInputBytes is an error. Every error is an InputError "NAME:LINE: expected ...".
#ifndef CODI_COMMON_TOKENIZER_H_
#define CODI_COMMON_TOKENIZER_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.h"

namespace codi {

// The largest text file any reader takes (bytes).
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

struct Token {
  std::string text;  // without quotes and escapes
  int line = 0;
  bool quoted = false;
};

// One line that holds tokens.
struct Line {
  int number = 0;
  std::vector<Token> tokens;
};

class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string name);

  const std::string& name() const { return name_; }
  // The lines that hold tokens, in order.
  const std::vector<Line>& lines() const { return lines_; }
  // The line of the last token, 1 when there is none (for "unexpected end" errors).
  int last_line() const { return last_line_; }

  // A cursor over all tokens, line after line.
  bool done() const;
  // The next token; at the end of the file fails with "unexpected end of file, expected WHAT".
  const Token& Next(const std::string& expected);
  // True when the next token is on the given line.
  bool MoreOnLine(int line) const;

  [[noreturn]] void Fail(int line, const std::string& what) const;

  // The conversions below of a token (a quoted token is never a number); errors name the
  // token's line.
  std::int64_t Integer(const Token& t, std::int64_t lo, std::int64_t hi,
                       const std::string& what) const;
  std::uint64_t Unsigned(const Token& t, const std::string& what) const;
  double Real(const Token& t, double lo, double hi, const std::string& what) const;

 private:
  std::string name_;
  std::vector<Line> lines_;
  int last_line_ = 1;
  std::size_t line_ = 0, token_ = 0;  // the cursor
};

// Strict conversions of a value's text; each throws InputError "expected WHAT (LO..HI), found
// 'TEXT'" (no file or flag: the caller adds where the text came from).
// A decimal integer: optional '-', then digits (no '+', spaces, hex or exponent).
std::int64_t ToInteger(const std::string& text, std::int64_t lo, std::int64_t hi,
                       const std::string& what);
// A decimal integer 0..2^64-1.
std::uint64_t ToUnsigned(const std::string& text, const std::string& what);
// A finite decimal number ([-]digits[.digits][e[+-]digits]; no hex, inf or nan) in [lo, hi].
double ToReal(const std::string& text, double lo, double hi, const std::string& what);

// The shortest decimal text that reads back as exactly v (finite v).
std::string FormatReal(double v);
// text in double quotes with '"' and '\' escaped, so that Tokenizer reads it back as one token.
std::string Quote(const std::string& text);

}  // namespace codi

#endif  // CODI_COMMON_TOKENIZER_H_
