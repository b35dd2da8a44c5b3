#include "common/tokenizer.h"

#include <fmt/format.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace codi {

namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string Hex2(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", c);
  return buf;
}

// A token's text for a message: printable, at most 40 characters.
std::string Shown(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (out.size() >= 40) return out + "...";
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return out;
}

}  // namespace

Tokenizer::Tokenizer(std::string_view text, std::string name) : name_(std::move(name)) {
  if (text.size() > kMaxInputBytes) {
    Fail(1, "expected a text file of at most " + std::to_string(kMaxInputBytes >> 20) +
                " MiB, found " + std::to_string(text.size()) + " bytes");
  }
  int line = 1;
  std::size_t i = 0;
  Line current;
  auto end_line = [&]() {
    if (!current.tokens.empty()) {
      current.number = line;
      lines_.push_back(std::move(current));
    }
    current = Line();
  };
  while (i < text.size()) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      end_line();
      ++line;
      ++i;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (IsSpace(c)) {
      ++i;
    } else if (u < 0x20 || u == 0x7f) {
      Fail(line, "expected text, found the control byte " + Hex2(u) + " (not a text file?)");
    } else if (c == '"') {
      Token t{"", line, true};
      ++i;
      for (;;) {
        if (i >= text.size() || text[i] == '\n') Fail(line, "expected a closing '\"'");
        const char q = text[i++];
        if (q == '"') break;
        if (q == '\\') {
          if (i >= text.size() || (text[i] != '"' && text[i] != '\\')) {
            Fail(line, "expected \\\" or \\\\ after '\\' in a quoted token");
          }
          t.text += text[i++];
        } else if (static_cast<unsigned char>(q) < 0x20 && q != '\t') {
          Fail(line, "expected text, found the control byte " +
                         Hex2(static_cast<unsigned char>(q)) + " in a quoted token");
        } else {
          t.text += q;
        }
      }
      if (i < text.size() && !IsSpace(text[i]) && text[i] != '\n' && text[i] != '#') {
        Fail(line, "expected a space after a quoted token");
      }
      current.tokens.push_back(std::move(t));
    } else {
      const std::size_t start = i;
      while (i < text.size()) {
        const char d = text[i];
        const auto ud = static_cast<unsigned char>(d);
        if (d == '\n' || d == '#' || IsSpace(d) || ud < 0x20 || ud == 0x7f) break;
        ++i;
      }
      current.tokens.push_back({std::string(text.substr(start, i - start)), line, false});
    }
  }
  end_line();
  last_line_ = lines_.empty() ? 1 : lines_.back().number;
}

bool Tokenizer::done() const { return line_ >= lines_.size(); }

const Token& Tokenizer::Next(const std::string& expected) {
  if (done()) Fail(last_line_, "unexpected end of file, expected " + expected);
  const Token& t = lines_[line_].tokens[token_];
  if (++token_ == lines_[line_].tokens.size()) {
    ++line_;
    token_ = 0;
  }
  return t;
}

bool Tokenizer::MoreOnLine(int line) const { return !done() && lines_[line_].number == line; }

void Tokenizer::Fail(int line, const std::string& what) const {
  throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
}

std::int64_t ToInteger(const std::string& s, std::int64_t lo, std::int64_t hi,
                       const std::string& what) {
  const std::size_t first = (!s.empty() && s[0] == '-') ? 1 : 0;
  bool ok = s.size() > first && s.size() <= 20;
  for (std::size_t k = first; ok && k < s.size(); ++k) ok = s[k] >= '0' && s[k] <= '9';
  std::int64_t v = 0;
  if (ok) {
    errno = 0;
    const long long x = std::strtoll(s.c_str(), nullptr, 10);
    ok = errno == 0;
    v = x;
  }
  if (!ok || v < lo || v > hi) {
    throw InputError("expected " + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) +
                     "), found '" + Shown(s) + "'");
  }
  return v;
}

std::uint64_t ToUnsigned(const std::string& s, const std::string& what) {
  bool ok = !s.empty() && s.size() <= 20;
  for (char c : s) ok = ok && c >= '0' && c <= '9';
  std::uint64_t v = 0;
  if (ok) {
    errno = 0;
    v = std::strtoull(s.c_str(), nullptr, 10);
    ok = errno == 0;
  }
  if (!ok) {
    throw InputError("expected " + what + " (0..18446744073709551615), found '" + Shown(s) + "'");
  }
  return v;
}

double ToReal(const std::string& s, double lo, double hi, const std::string& what) {
  // [-]digits[.digits][(e|E)[+-]digits]
  std::size_t k = 0;
  auto digits = [&]() {
    const std::size_t start = k;
    while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
    return k > start;
  };
  bool ok = s.size() <= 64;
  if (ok && k < s.size() && s[k] == '-') ++k;
  ok = ok && digits();
  if (ok && k < s.size() && s[k] == '.') {
    ++k;
    ok = digits();
  }
  if (ok && k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    ++k;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    ok = digits();
  }
  ok = ok && k == s.size();
  double v = 0;
  if (ok) {
    errno = 0;
    v = std::strtod(s.c_str(), nullptr);
    // Underflow (a subnormal or a value that rounds to 0) is a number; overflow is not.
    ok = std::isfinite(v) && (errno == 0 || (errno == ERANGE && std::fabs(v) <= DBL_MIN));
  }
  if (!ok || !(v >= lo && v <= hi)) {
    throw InputError("expected " + what + " (" + FormatReal(lo) + ".." + FormatReal(hi) +
                     "), found '" + Shown(s) + "'");
  }
  return v;
}

namespace {

// A conversion of a token, its error prefixed with the token's place.
template <class F>
auto Converted(const Tokenizer& tz, const Token& t, const std::string& what, F convert) {
  if (t.quoted) tz.Fail(t.line, "expected " + what + ", found a quoted token");
  try {
    return convert(t.text);
  } catch (const InputError& e) {
    tz.Fail(t.line, e.what());
  }
}

}  // namespace

std::int64_t Tokenizer::Integer(const Token& t, std::int64_t lo, std::int64_t hi,
                                const std::string& what) const {
  return Converted(*this, t, what,
                   [&](const std::string& s) { return ToInteger(s, lo, hi, what); });
}

std::uint64_t Tokenizer::Unsigned(const Token& t, const std::string& what) const {
  return Converted(*this, t, what, [&](const std::string& s) { return ToUnsigned(s, what); });
}

double Tokenizer::Real(const Token& t, double lo, double hi, const std::string& what) const {
  return Converted(*this, t, what, [&](const std::string& s) { return ToReal(s, lo, hi, what); });
}

std::string FormatReal(double v) { return fmt::format("{}", v); }

std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace codi
