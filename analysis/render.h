// render.h: a grown module in 3-D, as an oblique-projection SVG: every neuron (a large dot with its
// number), the cells of its axon tree (squares) and dendrite tree (diamonds), all tinted with
// the neuron's own hue, so each tree reads as one colour; cells carrying a spike (sig 1) ringed.
// Cells are drawn back to front, translucent, and an optional z range (a slab) keeps large
// modules readable.
#ifndef CODI_ANALYSIS_RENDER_H_
#define CODI_ANALYSIS_RENDER_H_

#include <string>
#include <vector>

#include "analysis/network.h"

namespace codi {

struct RenderOptions {
  int z_lo = 0, z_hi = 63;  // the slab drawn
  std::string title;
};

std::string ModuleSvg(const Network& net, const std::vector<CellWord>& state,
                      const RenderOptions& options);

}  // namespace codi

#endif  // CODI_ANALYSIS_RENDER_H_
