#include "robot/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/svg_text.h"
#include "robot/khepera.h"

namespace codi::robot {

namespace {

std::string Fmt(double v) { return SvgNumber(v); }
std::string Escape(const std::string& s) { return SvgEscape(s); }

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

}  // namespace

std::string TrajectorySvg(const World& world, const std::vector<Pose>& path, bool crashed) {
  const double w = world.width(), h = world.height(), m = 20;
  // World y is up; SVG y is down.
  auto X = [&](double x) { return Fmt(x + m); };
  auto Y = [&](double y) { return Fmt(h - y + m); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Fmt(w + 2 * m) << "\" height=\""
    << Fmt(h + 2 * m) << "\" viewBox=\"0 0 " << Fmt(w + 2 * m) << " " << Fmt(h + 2 * m)
    << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<rect x=\"" << X(0) << "\" y=\"" << Y(h) << "\" width=\"" << Fmt(w) << "\" height=\""
    << Fmt(h) << "\" fill=\"none\" stroke=\"black\" stroke-width=\"4\"/>\n";
  for (const Box& b : world.boxes()) {
    s << "<rect x=\"" << X(b.x) << "\" y=\"" << Y(b.y + b.h) << "\" width=\"" << Fmt(b.w)
      << "\" height=\"" << Fmt(b.h) << "\" fill=\"#888\" stroke=\"black\" stroke-width=\"2\"/>\n";
  }
  for (const Segment& g : world.walls()) {
    s << "<line x1=\"" << X(g.a.x()) << "\" y1=\"" << Y(g.a.y()) << "\" x2=\"" << X(g.b.x())
      << "\" y2=\"" << Y(g.b.y()) << "\" stroke=\"black\" stroke-width=\"4\"/>\n";
  }
  const Vec2& o = world.centre();
  s << "<circle cx=\"" << X(o.x()) << "\" cy=\"" << Y(o.y())
    << "\" r=\"6\" fill=\"none\" stroke=\"#555\"/><text x=\"" << X(o.x() + 10) << "\" y=\""
    << Y(o.y() - 4) << "\" font-size=\"16\">O</text>\n";
  if (!path.empty()) {
    s << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"";
    std::size_t stride = std::max<std::size_t>(1, path.size() / 20000);
    for (std::size_t i = 0; i < path.size(); i += stride) {
      s << X(path[i].p.x()) << "," << Y(path[i].p.y()) << " ";
    }
    s << X(path.back().p.x()) << "," << Y(path.back().p.y()) << "\"/>\n";
    const Pose& st = path.front();
    s << "<circle cx=\"" << X(st.p.x()) << "\" cy=\"" << Y(st.p.y()) << "\" r=\""
      << Fmt(kBodyRadius) << "\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"3\"/>\n";
    s << "<line x1=\"" << X(st.p.x()) << "\" y1=\"" << Y(st.p.y()) << "\" x2=\""
      << X(st.p.x() + kBodyRadius * std::cos(st.heading)) << "\" y2=\""
      << Y(st.p.y() + kBodyRadius * std::sin(st.heading))
      << "\" stroke=\"#2ca02c\" stroke-width=\"3\"/><text x=\"" << X(st.p.x() + 32) << "\" y=\""
      << Y(st.p.y() + 32) << "\" font-size=\"16\">S</text>\n";
    const Pose& end = path.back();
    if (crashed) {
      const double r = 14;
      s << "<path d=\"M" << X(end.p.x() - r) << " " << Y(end.p.y() - r) << " L" << X(end.p.x() + r)
        << " " << Y(end.p.y() + r) << " M" << X(end.p.x() - r) << " " << Y(end.p.y() + r) << " L"
        << X(end.p.x() + r) << " " << Y(end.p.y() - r)
        << "\" stroke=\"#d62728\" stroke-width=\"4\"/>\n";
    } else {
      s << "<circle cx=\"" << X(end.p.x()) << "\" cy=\"" << Y(end.p.y()) << "\" r=\""
        << Fmt(kBodyRadius) << "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

std::string SnapshotSvg(const World& world, const std::vector<Pose>& path, const Pose& pose,
                        const int readings[8], const std::string& title) {
  std::string s = TrajectorySvg(world, path, false);
  s.resize(s.rfind("</svg>"));
  const double h = world.height(), m = 20;
  auto X = [&](double x) { return Fmt(x + m); };
  auto Y = [&](double y) { return Fmt(h - y + m); };
  std::ostringstream o;
  o << "<circle cx=\"" << X(pose.p.x()) << "\" cy=\"" << Y(pose.p.y()) << "\" r=\""
    << Fmt(kBodyRadius) << "\" fill=\"#ffe0c0\" fill-opacity=\"0.6\" stroke=\"#ff7f0e\" "
    << "stroke-width=\"2\"/>\n";
  const double c = std::cos(pose.heading), sn = std::sin(pose.heading);
  for (int k = 0; k < kSensorCount; ++k) {
    const SensorMount& mt = kSensorMounts[static_cast<std::size_t>(k)];
    const Vec2 at = pose.p + Vec2(c * mt.x - sn * mt.y, sn * mt.x + c * mt.y);
    const double dir = pose.heading + mt.facing;
    const Vec2 end = at + 60 * Vec2(std::cos(dir), std::sin(dir));
    const Vec2 text = at + 75 * Vec2(std::cos(dir), std::sin(dir));
    o << "<line x1=\"" << X(at.x()) << "\" y1=\"" << Y(at.y()) << "\" x2=\"" << X(end.x())
      << "\" y2=\"" << Y(end.y()) << "\" stroke=\"#d62728\" stroke-opacity=\"0.7\" stroke-width=\""
      << Fmt(1 + readings[k] / 200.0) << "\"/><text x=\"" << X(text.x()) << "\" y=\"" << Y(text.y())
      << "\" font-size=\"12\" text-anchor=\"middle\">" << k << ": " << readings[k] << "</text>\n";
  }
  o << "<text x=\"" << Fmt(m + 8) << "\" y=\"" << Fmt(m + 22) << "\" font-size=\"16\">"
    << Escape(title) << "</text>\n</svg>\n";
  return s + o.str();
}

std::string LinePlotSvg(const std::string& title, const std::vector<Series>& series, bool stacked,
                        long steps_per_value) {
  std::size_t steps = 1;
  double lo = 0, hi = 0;
  for (const Series& se : series) {
    steps = std::max(steps, se.values.size());
    for (double v : se.values) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (hi == lo) hi = lo + 1;
  const double left = 90, right = 20, top = 40, plot_w = 900;
  const double band = stacked ? 40 : 300;
  const std::size_t bands = stacked ? std::max<std::size_t>(series.size(), 1) : 1;
  const double plot_h = band * static_cast<double>(bands);
  const double width = left + plot_w + right, height = top + plot_h + 40;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Fmt(width) << "\" height=\""
    << Fmt(height) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << Fmt(left) << "\" y=\"24\" font-size=\"18\">" << Escape(title) << "</text>\n";
  const std::size_t stride = std::max<std::size_t>(1, steps / 4000);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& se = series[k];
    const double y0 = top + (stacked ? band * static_cast<double>(k) : 0);
    const double bh = stacked ? band * 0.8 : band;
    const char* colour = kColours[k % (sizeof kColours / sizeof kColours[0])];
    s << "<rect x=\"" << Fmt(left) << "\" y=\"" << Fmt(y0) << "\" width=\"" << Fmt(plot_w)
      << "\" height=\"" << Fmt(bh) << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
    if (stacked || k == 0) {
      s << "<text x=\"4\" y=\"" << Fmt(y0 + bh / 2 + 5) << "\" font-size=\"12\">"
        << (stacked ? Escape(se.name) : Fmt(hi) + " .. " + Fmt(lo)) << "</text>\n";
    }
    if (!stacked) {
      s << "<text x=\"" << Fmt(left + 10 + 160 * static_cast<double>(k)) << "\" y=\""
        << Fmt(top + plot_h + 30) << "\" font-size=\"14\" fill=\"" << colour << "\">"
        << Escape(se.name) << "</text>\n";
    }
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1\" points=\"";
    for (std::size_t i = 0; i < se.values.size(); i += stride) {
      const double x = left + plot_w * static_cast<double>(i) / static_cast<double>(steps);
      const double y = y0 + bh - bh * (se.values[i] - lo) / (hi - lo);
      s << Fmt(x) << "," << Fmt(y) << " ";
    }
    s << "\"/>\n";
  }
  s << "<text x=\"" << Fmt(left) << "\" y=\"" << Fmt(height - 4) << "\" font-size=\"12\">step 0 .. "
    << static_cast<long>(steps) * steps_per_value << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace codi::robot
