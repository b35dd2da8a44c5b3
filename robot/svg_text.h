// svg_text.h: text for SVG files: numbers with one decimal, and escaped strings.
#ifndef CODI_ROBOT_SVG_TEXT_H_
#define CODI_ROBOT_SVG_TEXT_H_

#include <cstdio>
#include <string>

namespace codi::robot {

inline std::string SvgNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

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

}  // namespace codi::robot

#endif  // CODI_ROBOT_SVG_TEXT_H_
