// network.h: the neural network a grown CoDi-1Bit module holds, read exactly from its state
// (spec sections 5-6): every neuron with its axon and dendrite trees, and every link A -> B
// with its sign and its delays, one per path a spike of A can take into B's counter.
//
// A spike of A (A's sig = 1 after step t) is in an axon cell of A at depth k (k cells from A
// along the tree) after step t + k. It enters B's sum through face f (the direction from B to
// the cell it comes from) either directly, from A itself (B on A's axon axis) or from an axon
// cell of A next to B, or through B's dendrite tree rooted at face f: from a contact cell next
// to a dendrite cell at depth b (b cells from B) it reaches B's sum b steps later. So a path's
// delay, the signaling steps from A firing to the spike counting in B's sum, is k + 1 + b, and
// its sign is B's sign bit for face f. Paths of one link (A, B, f) with the same delay meet in
// the dendrite tree on the same step: XOR dendrites cancel them in pairs, OR dendrites merge
// them into one spike; Link::net gives what arrives per delay.
#ifndef CODI_ANALYSIS_NETWORK_H_
#define CODI_ANALYSIS_NETWORK_H_

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "format/cell.h"
#include "format/genome.h"

namespace codi {

struct NeuronInfo {
  int id = 0;  // 1.. in cell-index order
  int cell = 0;
  int axis = 0;                     // of its axon: 0 x, 1 y, 2 z
  std::vector<int> axon_cells;      // every AXON cell whose parent chain ends at this neuron
  std::vector<int> dendrite_cells;  // every DENDRITE cell whose parent chain ends here
};

struct Link {
  int from = 0, to = 0;     // neuron ids
  int face = 0;             // direction from `to` toward where the spike arrives (spec 1)
  int sign = 1;             // +1 excitatory, -1 inhibitory: `to`'s sign bit for `face`
  std::vector<int> delays;  // one per path, ascending (repeats possible)
  std::vector<std::pair<int, int>> net;  // (delay, spikes that arrive: 0 or 1), ascending delay
};

struct Network {
  Size size;
  Dendrite dendrite = Dendrite::kXor;
  std::vector<NeuronInfo> neurons;
  std::vector<Link> links;  // ordered by (from, to, face)
  std::vector<int> owner;   // per cell: the id of the neuron whose tree it is in, or 0
};

// The network of a grown state (a dump after growth) and the genome it grew from (the neurons'
// sign masks). Throws std::invalid_argument when the sizes disagree.
Network ExtractNetwork(const std::vector<CellWord>& grown, const Genome& genome, Dendrite dendrite);

// What each neuron's sum takes in on the next signaling step, read off a state (spec 6):
// out[k] has bit f set when the k-th neuron (cell-index order) receives a 1 on face f.
std::vector<int> NeuronReceptions(const std::vector<CellWord>& state, const Size& size);

// The receptions a single spike of neuron `from` (id) predicts, with nothing else firing:
// (step, neuron index k, face) for every link from it and every delay whose net is 1, the
// spike fired on step 0.
struct Reception {
  int step, neuron, face;
  bool operator<(const Reception& o) const;
  bool operator==(const Reception& o) const;
};
std::vector<Reception> PredictedReceptions(const Network& net, int from);

// Per neuron (index): whether it lies on a path of links from some neuron of `from` to some
// neuron of `to` (ids), counting only links through which a spike arrives (some net of 1).
// The ends themselves are on the path when they connect.
std::vector<bool> OnPaths(const Network& net, const std::vector<int>& from,
                          const std::vector<int>& to);

// network.json: {"size", "dendrite", "neurons": [{"id", "cell", "pos", "axis", "axon_cells",
// "dendrite_cells", "axon", "dendrite", plus the fields of extra[k] (an object)}], "links":
// [{"from", "to", "face", "sign", "delays", "net"}]}.
std::string NetworkJson(const Network& net, const std::vector<nlohmann::ordered_json>& extra);

}  // namespace codi

#endif  // CODI_ANALYSIS_NETWORK_H_
