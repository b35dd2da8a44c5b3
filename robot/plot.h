// plot.h: time-series figures as SVG for people: stacked panels over one shared x axis, each
// with its own y axis, ticks and label, series drawn as lines or steps, a legend outside the
// plotting area (so it never covers a curve), and shaded spans marking events.
#ifndef CODI_ROBOT_PLOT_H_
#define CODI_ROBOT_PLOT_H_

#include <string>
#include <vector>

namespace codi::robot {

struct PlotSeries {
  std::string name;          // in the legend
  std::vector<double> x, y;  // points, x ascending
  bool step = false;         // held until the next x (wheel speeds), else a line
};

struct PlotPanel {
  std::string label;  // the y axis label, left of the panel
  std::vector<PlotSeries> series;
  double y_lo = 0, y_hi = 0;  // the y range; equal: from the data
  double height = 120;        // pixels
};

// [x0, x1) spans shaded across every panel, with a legend entry.
struct PlotSpans {
  std::string name;
  std::string colour;  // an SVG colour
  std::vector<std::pair<double, double>> spans;
};

std::string PanelsSvg(const std::string& title, const std::string& x_label,
                      const std::vector<PlotPanel>& panels, const std::vector<PlotSpans>& marks);

// About n round tick values covering [lo, hi] (steps of 1, 2 or 5 times a power of ten).
std::vector<double> Ticks(double lo, double hi, int n);

}  // namespace codi::robot

#endif  // CODI_ROBOT_PLOT_H_
