// svg_text.h: text for SVG files: numbers with one decimal, and escaped strings.
#ifndef CODI_COMMON_SVG_TEXT_H_
#define CODI_COMMON_SVG_TEXT_H_

#include <fmt/format.h>

#include <string>

namespace codi {

inline std::string SvgNumber(double v) { return fmt::format("{:.1f}", v); }

inline std::string SvgEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace codi

#endif  // CODI_COMMON_SVG_TEXT_H_
