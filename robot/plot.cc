#include "robot/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/svg_text.h"

namespace codi::robot {

namespace {

std::string Num(double v) { return SvgNumber(v); }
std::string Escape(const std::string& s) { return SvgEscape(s); }

// A tick label: the shortest form of v.
std::string Label(double v) { return fmt::format("{:g}", std::fabs(v) < 1e-12 ? 0.0 : v); }

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

}  // namespace

std::vector<double> Ticks(double lo, double hi, int n) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push_back(t);
  return out;
}

std::string PanelsSvg(const std::string& title, const std::string& x_label,
                      const std::vector<PlotPanel>& panels, const std::vector<PlotSpans>& marks) {
  double x_lo = 0, x_hi = 0;
  bool any = false;
  for (const PlotPanel& p : panels) {
    for (const PlotSeries& s : p.series) {
      for (double x : s.x) {
        x_lo = any ? std::min(x_lo, x) : x;
        x_hi = any ? std::max(x_hi, x) : x;
        any = true;
      }
    }
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1;
  const double left = 150, plot_w = 820, legend_w = 260, top = 50, gap = 18, bottom = 60;
  double total_h = 0;
  for (const PlotPanel& p : panels) total_h += p.height + gap;
  const double width = left + plot_w + legend_w, height = top + total_h + bottom;
  auto px = [&](double x) { return left + plot_w * (x - x_lo) / (x_hi - x_lo); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(width) << "\" height=\""
    << Num(height) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << Num(left) << "\" y=\"28\" font-size=\"18\">" << Escape(title) << "</text>\n";
  // Event spans behind everything.
  for (const PlotSpans& m : marks) {
    for (const auto& [a, b] : m.spans) {
      const double xa = px(std::max(a, x_lo)), xb = px(std::min(b, x_hi));
      if (xb <= xa) continue;
      s << "<rect x=\"" << Num(xa) << "\" y=\"" << Num(top) << "\" width=\"" << Num(xb - xa)
        << "\" height=\"" << Num(total_h - gap) << "\" fill=\"" << m.colour
        << "\" fill-opacity=\"0.12\"/>\n";
    }
  }
  double y0 = top;
  int colour = 0;
  double legend_y = top + 12;
  for (const PlotPanel& p : panels) {
    double lo = p.y_lo, hi = p.y_hi;
    if (!(hi > lo)) {
      bool first = true;
      for (const PlotSeries& se : p.series) {
        for (double v : se.y) {
          lo = first ? v : std::min(lo, v);
          hi = first ? v : std::max(hi, v);
          first = false;
        }
      }
      if (!(hi > lo)) {
        lo -= 1;
        hi += 1;
      }
    }
    const double h = p.height;
    auto py = [&](double v) { return y0 + h - h * (v - lo) / (hi - lo); };
    s << "<rect x=\"" << Num(left) << "\" y=\"" << Num(y0) << "\" width=\"" << Num(plot_w)
      << "\" height=\"" << Num(h) << "\" fill=\"none\" stroke=\"#999\"/>\n";
    const std::vector<double> yt = Ticks(lo, hi, h >= 90 ? 4 : 3);
    for (double t : yt) {
      s << "<line x1=\"" << Num(left - 5) << "\" y1=\"" << Num(py(t)) << "\" x2=\"" << Num(left)
        << "\" y2=\"" << Num(py(t)) << "\" stroke=\"#333\"/>"
        << "<text x=\"" << Num(left - 8) << "\" y=\"" << Num(py(t) + 4)
        << "\" font-size=\"11\" text-anchor=\"end\">" << Label(t) << "</text>\n";
      s << "<line x1=\"" << Num(left) << "\" y1=\"" << Num(py(t)) << "\" x2=\""
        << Num(left + plot_w) << "\" y2=\"" << Num(py(t))
        << "\" stroke=\"#eee\" stroke-width=\"1\"/>\n";
    }
    s << "<text x=\"12\" y=\"" << Num(y0 + h / 2 + 4) << "\" font-size=\"12\">" << Escape(p.label)
      << "</text>\n";
    for (const PlotSeries& se : p.series) {
      const char* c =
          kColours[static_cast<std::size_t>(colour++) % (sizeof kColours / sizeof kColours[0])];
      s << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.5\" points=\"";
      for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
        const double v = std::clamp(se.y[i], lo, hi);
        if (se.step && i > 0) s << Num(px(se.x[i])) << "," << Num(py(se.y[i - 1])) << " ";
        s << Num(px(se.x[i])) << "," << Num(py(v)) << " ";
      }
      s << "\"/>\n";
      if (p.series.size() > 1 || !se.name.empty()) {
        s << "<line x1=\"" << Num(left + plot_w + 14) << "\" y1=\"" << Num(legend_y - 4)
          << "\" x2=\"" << Num(left + plot_w + 34) << "\" y2=\"" << Num(legend_y - 4)
          << "\" stroke=\"" << c << "\" stroke-width=\"3\"/><text x=\"" << Num(left + plot_w + 40)
          << "\" y=\"" << Num(legend_y) << "\" font-size=\"12\">" << Escape(se.name) << "</text>\n";
        legend_y += 16;
      }
    }
    legend_y = std::max(legend_y, y0 + h + gap + 12);
    y0 += h + gap;
  }
  for (const PlotSpans& m : marks) {
    s << "<rect x=\"" << Num(left + plot_w + 14) << "\" y=\"" << Num(legend_y - 11)
      << "\" width=\"20\" height=\"10\" fill=\"" << m.colour
      << "\" fill-opacity=\"0.35\"/><text x=\"" << Num(left + plot_w + 40) << "\" y=\""
      << Num(legend_y) << "\" font-size=\"12\">" << Escape(m.name) << "</text>\n";
    legend_y += 16;
  }
  // The shared x axis under the last panel.
  const double axis_y = y0 - gap;
  for (double t : Ticks(x_lo, x_hi, 8)) {
    s << "<line x1=\"" << Num(px(t)) << "\" y1=\"" << Num(axis_y) << "\" x2=\"" << Num(px(t))
      << "\" y2=\"" << Num(axis_y + 5) << "\" stroke=\"#333\"/><text x=\"" << Num(px(t))
      << "\" y=\"" << Num(axis_y + 18) << "\" font-size=\"11\" text-anchor=\"middle\">" << Label(t)
      << "</text>\n";
  }
  s << "<text x=\"" << Num(left + plot_w / 2) << "\" y=\"" << Num(axis_y + 40)
    << "\" font-size=\"13\" text-anchor=\"middle\">" << Escape(x_label) << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace codi::robot
