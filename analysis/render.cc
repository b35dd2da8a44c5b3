#include "analysis/render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/svg_text.h"

namespace codi {

namespace {

std::string Num(double v) { return SvgNumber(v); }

// The neuron's hue (degrees), spread by the golden angle so neighbours differ.
double Hue(int id) { return std::fmod(id * 137.508, 360.0); }

std::string Hsl(double hue, int sat, int light) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "hsl(%.0f,%d%%,%d%%)", hue, sat, light);
  return buf;
}

}  // namespace

std::string ModuleSvg(const Network& net, const std::vector<CellWord>& state,
                      const RenderOptions& o) {
  const Size& s = net.size;
  const int z_lo = std::max(0, o.z_lo), z_hi = std::min(s.z - 1, o.z_hi);
  // An oblique view: x to the right, y receding up and to the right, z up. Cells keep apart
  // (an isometric view would stack every (1,1,1) diagonal on one point).
  const int layers = z_hi - z_lo + 1;
  const double a =
      std::min(80.0, std::min(900.0 / (s.x + 0.45 * s.y + 1), 700.0 / (layers + 0.35 * s.y + 1)));
  const double width = (s.x + 0.45 * s.y + 1) * a + 320;
  const double height = (layers + 0.35 * s.y + 1) * a + 120;
  const double ox = 60, oy = 80 + (layers + 0.35 * s.y) * a;
  auto X = [&](double x, double y) { return ox + (x + 0.45 * y + 0.5) * a; };
  auto Y = [&](double /*x*/, double y, double z) { return oy - ((z - z_lo) + 0.35 * y + 0.5) * a; };
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(width) << "\" height=\""
      << Num(height) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"20\" y=\"28\" "
      << "font-size=\"18\">" << o.title << "</text>\n";
  // The slab's floor and the three axes.
  auto line = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    out << "<line x1=\"" << Num(X(x0, y0)) << "\" y1=\"" << Num(Y(x0, y0, z0)) << "\" x2=\""
        << Num(X(x1, y1)) << "\" y2=\"" << Num(Y(x1, y1, z1))
        << "\" stroke=\"#bbb\" stroke-width=\"1\"/>\n";
  };
  const double ex = s.x - 0.5, ey = s.y - 0.5, b = -0.5;
  line(b, b, z_lo - 0.5, ex, b, z_lo - 0.5);
  line(b, b, z_lo - 0.5, b, ey, z_lo - 0.5);
  line(ex, b, z_lo - 0.5, ex, ey, z_lo - 0.5);
  line(b, ey, z_lo - 0.5, ex, ey, z_lo - 0.5);
  line(b, b, z_lo - 0.5, b, b, z_hi + 0.5);
  out << "<text x=\"" << Num(X(ex + 0.6, b)) << "\" y=\"" << Num(Y(ex + 0.6, b, z_lo - 0.5))
      << "\" font-size=\"13\">x</text><text x=\"" << Num(X(b, ey + 0.8) - 4) << "\" y=\""
      << Num(Y(b, ey + 0.8, z_lo - 0.5)) << "\" font-size=\"13\">y</text><text x=\""
      << Num(X(b, b) - 4) << "\" y=\"" << Num(Y(b, b, z_hi + 0.8)) << "\" font-size=\"13\">z "
      << z_lo << ".." << z_hi << "</text>\n";
  // Back to front: larger y is farther; within a depth, lower cells first.
  std::vector<int> cells;
  for (int i = 0; i < s.cells(); ++i) {
    const int z = i / (s.x * s.y);
    if (z >= z_lo && z <= z_hi && CellTypeOf(state[static_cast<std::size_t>(i)]) != kBlank) {
      cells.push_back(i);
    }
  }
  auto far = [&](int i) { return (i / s.x) % s.y; };
  std::stable_sort(cells.begin(), cells.end(), [&](int p, int q) { return far(p) > far(q); });
  const double r = a * 0.15;
  for (int i : cells) {
    const CellWord w = state[static_cast<std::size_t>(i)];
    const int x = i % s.x, y = (i / s.x) % s.y, z = i / (s.x * s.y);
    const double px = X(x, y), py = Y(x, y, z);
    const int id = net.owner[static_cast<std::size_t>(i)];
    const double hue = Hue(id);
    const std::string ring = CellSigOf(w) ? " stroke=\"#ffb000\" stroke-width=\"3\"" : "";
    switch (CellTypeOf(w)) {
      case kNeuron:
        out << "<circle cx=\"" << Num(px) << "\" cy=\"" << Num(py) << "\" r=\"" << Num(r * 1.8)
            << "\" fill=\"" << Hsl(hue, 70, 38) << "\"" << ring << "/><text x=\"" << Num(px)
            << "\" y=\"" << Num(py + 4) << "\" font-size=\"" << Num(std::max(8.0, r * 1.3))
            << "\" fill=\"white\" text-anchor=\"middle\">" << id << "</text>\n";
        break;
      case kAxon:
        out << "<rect x=\"" << Num(px - r) << "\" y=\"" << Num(py - r) << "\" width=\""
            << Num(2 * r) << "\" height=\"" << Num(2 * r) << "\" fill=\""
            << (id ? Hsl(hue, 70, 70) : "#ccc") << "\" fill-opacity=\"0.75\"" << ring << "/>\n";
        break;
      default:  // dendrite
        out << "<path d=\"M" << Num(px) << " " << Num(py - r * 1.2) << " L" << Num(px + r * 1.2)
            << " " << Num(py) << " L" << Num(px) << " " << Num(py + r * 1.2) << " L"
            << Num(px - r * 1.2) << " " << Num(py) << " Z\" fill=\""
            << (id ? Hsl(hue, 45, 55) : "#aaa") << "\" fill-opacity=\"0.6\"" << ring << "/>\n";
        break;
    }
  }
  // The legend.
  const double lx = width - 220, ly = 60;
  out << "<circle cx=\"" << Num(lx) << "\" cy=\"" << Num(ly) << "\" r=\"8\" fill=\""
      << Hsl(200, 70, 38) << "\"/><text x=\"" << Num(lx + 16) << "\" y=\"" << Num(ly + 4)
      << "\" font-size=\"13\">neuron (its number)</text>\n"
      << "<rect x=\"" << Num(lx - 6) << "\" y=\"" << Num(ly + 16) << "\" width=\"12\" "
      << "height=\"12\" fill=\"" << Hsl(200, 70, 70) << "\"/><text x=\"" << Num(lx + 16)
      << "\" y=\"" << Num(ly + 26) << "\" font-size=\"13\">axon cell</text>\n"
      << "<path d=\"M" << Num(lx) << " " << Num(ly + 38) << " l7 7 l-7 7 l-7 -7 Z\" fill=\""
      << Hsl(200, 45, 55) << "\"/><text x=\"" << Num(lx + 16) << "\" y=\"" << Num(ly + 50)
      << "\" font-size=\"13\">dendrite cell</text>\n"
      << "<circle cx=\"" << Num(lx) << "\" cy=\"" << Num(ly + 70) << "\" r=\"7\" fill=\"none\" "
      << "stroke=\"#ffb000\" stroke-width=\"3\"/><text x=\"" << Num(lx + 16) << "\" y=\""
      << Num(ly + 74) << "\" font-size=\"13\">carrying a spike</text>\n"
      << "<text x=\"" << Num(lx - 8) << "\" y=\"" << Num(ly + 98)
      << "\" font-size=\"12\">a tree has its neuron's hue</text>\n</svg>\n";
  return out.str();
}

}  // namespace codi
