#include "analysis/network.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "sim/reference_rule.h"

namespace codi {

namespace {

// Does a cell (word w) pass its sig to its neighbour in direction d (spec 6)?
bool Sends(CellWord w, int d) { return rule::PassesSignal(CellTypeOf(w), CellGateOf(w), d); }

struct TreeCell {
  int owner = -1;      // neuron cell, -1 none
  int depth = 0;       // cells from the neuron (the neuron's neighbour: 1)
  int root_face = -1;  // dendrites: direction from the neuron to the depth-1 ancestor
};

}  // namespace

bool Reception::operator<(const Reception& o) const {
  return std::tie(step, neuron, face) < std::tie(o.step, o.neuron, o.face);
}
bool Reception::operator==(const Reception& o) const {
  return step == o.step && neuron == o.neuron && face == o.face;
}

Network ExtractNetwork(const std::vector<CellWord>& grown, const Genome& genome,
                       Dendrite dendrite) {
  const Size& s = genome.size;
  const int n = s.cells();
  if (static_cast<int>(grown.size()) != n || static_cast<int>(genome.genes.size()) != n) {
    throw std::invalid_argument("the state and the genome are of different sizes");
  }
  Network net;
  net.size = s;
  net.dendrite = dendrite;
  net.owner.assign(static_cast<std::size_t>(n), 0);
  std::vector<int> id_of(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const CellWord w = grown[static_cast<std::size_t>(i)];
    if (CellTypeOf(w) != kNeuron) continue;
    NeuronInfo info;
    info.id = static_cast<int>(net.neurons.size()) + 1;
    info.cell = i;
    info.axis = Axis(CellGateOf(w));
    id_of[static_cast<std::size_t>(i)] = info.id;
    net.owner[static_cast<std::size_t>(i)] = info.id;
    net.neurons.push_back(info);
  }
  // Each tree cell's neuron and depth: its parent chain (gate) ends at a neuron through cells of
  // its own type. A chain that ends elsewhere, or never (no state grown by the rule has one),
  // leaves its cells without an owner.
  std::vector<TreeCell> tree(static_cast<std::size_t>(n));
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::vector<int> chain;
  for (int i = 0; i < n; ++i) {
    const int type = CellTypeOf(grown[static_cast<std::size_t>(i)]);
    if ((type != kAxon && type != kDendrite) || done[static_cast<std::size_t>(i)]) continue;
    chain.clear();
    TreeCell end;  // what the chain's last cell hangs from
    int c = i;
    for (;;) {
      chain.push_back(c);
      done[static_cast<std::size_t>(c)] = 1;
      const int parent = NeighbourOf(s, c, CellGateOf(grown[static_cast<std::size_t>(c)]));
      if (parent < 0) break;
      const CellWord pw = grown[static_cast<std::size_t>(parent)];
      if (CellTypeOf(pw) == kNeuron) {
        end = {parent, 0, Opp(CellGateOf(grown[static_cast<std::size_t>(c)]))};
        break;
      }
      if (CellTypeOf(pw) != type) break;
      if (done[static_cast<std::size_t>(parent)]) {
        end = tree[static_cast<std::size_t>(parent)];  // resolved, or owner -1 (on the chain)
        break;
      }
      c = parent;
    }
    for (std::size_t k = chain.size(); k-- > 0;) {
      if (end.owner >= 0) ++end.depth;
      tree[static_cast<std::size_t>(chain[k])] = end;
    }
  }
  for (int i = 0; i < n; ++i) {
    const TreeCell& t = tree[static_cast<std::size_t>(i)];
    if (t.owner < 0) continue;
    const int id = id_of[static_cast<std::size_t>(t.owner)];
    net.owner[static_cast<std::size_t>(i)] = id;
    NeuronInfo& info = net.neurons[static_cast<std::size_t>(id - 1)];
    (CellTypeOf(grown[static_cast<std::size_t>(i)]) == kAxon ? info.axon_cells
                                                             : info.dendrite_cells)
        .push_back(i);
  }
  // Every path: a source (the neuron, depth 0, or one of its axon cells) next to a receiver
  // (a neuron on a non-axon face, or a dendrite cell off its parent's side).
  std::map<std::tuple<int, int, int>, std::vector<int>> paths;  // (from, to, face) -> delays
  for (const NeuronInfo& a : net.neurons) {
    std::vector<std::pair<int, int>> sources{{a.cell, 0}};
    for (int c : a.axon_cells) sources.push_back({c, tree[static_cast<std::size_t>(c)].depth});
    for (const auto& [src, depth] : sources) {
      const CellWord sw = grown[static_cast<std::size_t>(src)];
      for (int d = 0; d < kDirections; ++d) {
        const int y = NeighbourOf(s, src, d);
        if (y < 0 || !Sends(sw, d)) continue;
        const CellWord yw = grown[static_cast<std::size_t>(y)];
        const int from_y = Opp(d);  // where the spike comes from, seen from y
        if (CellTypeOf(yw) == kNeuron) {
          if (Axis(from_y) == Axis(CellGateOf(yw))) continue;  // its own axon faces
          paths[{a.id, id_of[static_cast<std::size_t>(y)], from_y}].push_back(depth + 1);
        } else if (CellTypeOf(yw) == kDendrite) {
          const TreeCell& t = tree[static_cast<std::size_t>(y)];
          if (t.owner < 0 || from_y == CellGateOf(yw)) continue;
          paths[{a.id, id_of[static_cast<std::size_t>(t.owner)], t.root_face}].push_back(depth + 1 +
                                                                                         t.depth);
        }
      }
    }
  }
  for (auto& [key, delays] : paths) {
    Link link;
    std::tie(link.from, link.to, link.face) = key;
    const int to_cell = net.neurons[static_cast<std::size_t>(link.to - 1)].cell;
    link.sign =
        (GeneMask(genome.genes[static_cast<std::size_t>(to_cell)]) >> link.face) & 1 ? 1 : -1;
    std::sort(delays.begin(), delays.end());
    link.delays = delays;
    for (std::size_t k = 0; k < delays.size();) {
      std::size_t e = k;
      while (e < delays.size() && delays[e] == delays[k]) ++e;
      const int count = static_cast<int>(e - k);
      link.net.push_back({delays[k], dendrite == Dendrite::kOr ? 1 : count % 2});
      k = e;
    }
    net.links.push_back(std::move(link));
  }
  return net;
}

std::vector<int> NeuronReceptions(const std::vector<CellWord>& state, const Size& size) {
  std::vector<int> out;
  for (int i = 0; i < size.cells(); ++i) {
    const CellWord w = state[static_cast<std::size_t>(i)];
    if (CellTypeOf(w) != kNeuron) continue;
    int bits = 0;
    for (int f = 0; f < kDirections; ++f) {
      if (Axis(f) == Axis(CellGateOf(w))) continue;
      const int nb = NeighbourOf(size, i, f);
      if (nb < 0) continue;
      const CellWord nw = state[static_cast<std::size_t>(nb)];
      // Seen from the neighbour, this neuron lies in direction Opp(f); a dendrite sends to
      // its parent, which lies in its gate direction.
      if (CellSigOf(nw) && Sends(nw, Opp(f))) bits |= 1 << f;
    }
    out.push_back(bits);
  }
  return out;
}

std::vector<Reception> PredictedReceptions(const Network& net, int from) {
  std::vector<Reception> out;
  for (const Link& l : net.links) {
    if (l.from != from) continue;
    for (const auto& [delay, spikes] : l.net) {
      if (spikes) out.push_back({delay, l.to - 1, l.face});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<bool> OnPaths(const Network& net, const std::vector<int>& from,
                          const std::vector<int>& to) {
  const std::size_t n = net.neurons.size();
  std::vector<std::vector<int>> out(n), in(n);
  for (const Link& l : net.links) {
    bool carries = false;
    for (const auto& d : l.net) carries = carries || d.second != 0;
    if (!carries) continue;
    out[static_cast<std::size_t>(l.from - 1)].push_back(l.to - 1);
    in[static_cast<std::size_t>(l.to - 1)].push_back(l.from - 1);
  }
  auto reach = [n](const std::vector<int>& starts, const std::vector<std::vector<int>>& edges) {
    std::vector<bool> seen(n, false);
    std::vector<int> stack;
    for (int id : starts) {
      if (id >= 1 && static_cast<std::size_t>(id) <= n && !seen[static_cast<std::size_t>(id - 1)]) {
        seen[static_cast<std::size_t>(id - 1)] = true;
        stack.push_back(id - 1);
      }
    }
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      for (int m : edges[static_cast<std::size_t>(k)]) {
        if (!seen[static_cast<std::size_t>(m)]) {
          seen[static_cast<std::size_t>(m)] = true;
          stack.push_back(m);
        }
      }
    }
    return seen;
  };
  const std::vector<bool> forward = reach(from, out), backward = reach(to, in);
  std::vector<bool> on(n);
  for (std::size_t k = 0; k < n; ++k) on[k] = forward[k] && backward[k];
  return on;
}

std::string NetworkJson(const Network& net, const std::vector<nlohmann::ordered_json>& extra) {
  using Json = nlohmann::ordered_json;
  const Size& sz = net.size;
  Json out;
  out["size"] = {sz.x, sz.y, sz.z};
  out["dendrite"] = DendriteName(net.dendrite);
  Json neurons = Json::array();
  for (std::size_t k = 0; k < net.neurons.size(); ++k) {
    const NeuronInfo& nr = net.neurons[k];
    const int c = nr.cell;
    Json n;
    n["id"] = nr.id;
    n["cell"] = c;
    n["pos"] = {c % sz.x, c / sz.x % sz.y, c / (sz.x * sz.y)};
    n["axis"] = std::string(1, "xyz"[nr.axis]);
    n["axon_cells"] = nr.axon_cells.size();
    n["dendrite_cells"] = nr.dendrite_cells.size();
    n["axon"] = nr.axon_cells;
    n["dendrite"] = nr.dendrite_cells;
    if (k < extra.size() && extra[k].is_object()) n.update(extra[k]);
    neurons.push_back(std::move(n));
  }
  out["neurons"] = std::move(neurons);
  Json links = Json::array();
  for (const Link& l : net.links) {
    Json j;
    j["from"] = l.from;
    j["to"] = l.to;
    j["face"] = DirectionName(l.face);
    j["sign"] = l.sign > 0 ? "+" : "-";
    j["delays"] = l.delays;
    Json nets = Json::array();
    for (const auto& [delay, count] : l.net) nets.push_back({delay, count});
    j["net"] = std::move(nets);
    links.push_back(std::move(j));
  }
  out["links"] = std::move(links);
  return out.dump(1) + "\n";
}

}  // namespace codi
