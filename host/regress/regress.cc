#include "host/regress/regress.h"

#include <algorithm>
#include <stdexcept>

#include "common/printf.h"
#include "sim/engine_factory.h"
#include "sim/reference_rule.h"

namespace codi {

RegressEngine FactoryEngine(const std::string& name) {
  RegressEngine e;
  e.name = name;
  e.make = [name](const MachineParams& m, int lanes) {
    EngineOptions o;
    o.lanes = lanes;
    o.threads = 1;
    return MakeEngine(name, m, o);
  };
  return e;
}

namespace {

// Compares lane l of every engine with the first after a step; fills d on a difference.
bool Differs(const std::vector<std::vector<CellWord>>& after, int lane, Divergence* d) {
  const std::vector<CellWord>& want = after[0];
  int first = -1, count = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    bool same = true;
    for (std::size_t e = 1; e < after.size(); ++e) same = same && after[e][i] == want[i];
    if (same) continue;
    if (first < 0) first = static_cast<int>(i);
    ++count;
  }
  if (first < 0) return false;
  d->lane = lane;
  d->cell = first;
  d->cells = count;
  d->values.clear();
  for (const auto& a : after) d->values.push_back(a[static_cast<std::size_t>(first)]);
  return true;
}

}  // namespace

namespace {

// One batch of cases on every engine: the stepping engines' lanes and the traced engines'
// states, compared lane by lane after each step.
class Batch {
 public:
  Batch(const std::vector<RegressEngine>& engines, const std::vector<RegressCase>& cases)
      : engines_(engines),
        cases_(cases),
        lanes_(static_cast<int>(cases.size())),
        stepping_(engines.size()),
        traces_(engines.size()),
        before_(cases.size()),
        lane_grown_(cases.size(), 0) {
    bool stepping = false;
    for (std::size_t k = 0; k < engines.size(); ++k) {
      if (engines[k].trace) {
        for (const RegressCase& c : cases) traces_[k].push_back(engines[k].trace(c));
      } else {
        stepping_[k] = engines[k].make(cases[0].machine, lanes_);
        stepping = true;
      }
    }
    if (!stepping) throw std::invalid_argument("RunCases: one engine at least must step");
  }

  template <class F>
  void Each(F f) {
    for (auto& e : stepping_) {
      if (e) f(*e);
    }
  }

  // After a step: every lane compared; true on the first difference (d filled).
  bool Compare(const std::string& phase, int step, int grown, RegressStats* stats, Divergence* d) {
    const std::size_t cells = static_cast<std::size_t>(cases_[0].machine.size.cells());
    for (int l = 0; l < lanes_; ++l) {
      const std::size_t lane = static_cast<std::size_t>(l);
      std::vector<std::vector<CellWord>> after;
      for (std::size_t k = 0; k < engines_.size(); ++k) {
        after.push_back(stepping_[k] ? stepping_[k]->Dump(l) : Traced(k, lane, phase, step));
        after.back().resize(cells, 0x3ff);  // a short trace differs
      }
      if (stats) ++stats->steps;
      if (Differs(after, l, d)) {
        d->case_index = cases_[lane].index;
        d->phase = phase;
        d->step = step;
        d->growth_steps = lane_grown_[lane] > 0 ? lane_grown_[lane] : grown;
        d->before = before_[lane];
        return true;
      }
      if (phase == "growth" && lane_grown_[lane] == 0 && after[0] == before_[lane]) {
        lane_grown_[lane] = step;  // its first growth step that changed nothing
      }
      before_[lane] = std::move(after[0]);
    }
    return false;
  }

 private:
  // A traced lane's state: after loading, after growth step j (held once its growth ended),
  // after signaling step s.
  std::vector<CellWord> Traced(std::size_t k, std::size_t lane, const std::string& phase,
                               int step) const {
    const std::vector<std::vector<CellWord>>& t = traces_[k][lane];
    const int grown = static_cast<int>(t.size()) - 1 - cases_[lane].signal_steps();
    const int at = phase == "load"     ? 0
                   : phase == "growth" ? std::min(step, grown)
                                       : grown + 1 + step;
    return at >= 0 && at < static_cast<int>(t.size()) ? t[static_cast<std::size_t>(at)]
                                                      : std::vector<CellWord>();
  }

  const std::vector<RegressEngine>& engines_;
  const std::vector<RegressCase>& cases_;
  int lanes_;
  std::vector<std::unique_ptr<Engine>> stepping_;                        // null for a traced engine
  std::vector<std::vector<std::vector<std::vector<CellWord>>>> traces_;  // [engine][lane][state]
  std::vector<std::vector<CellWord>> before_;  // the first engine's lane before the step
  std::vector<int> lane_grown_;
};

}  // namespace

std::optional<Divergence> RunCases(const std::vector<RegressEngine>& engines,
                                   const std::vector<RegressCase>& cases, RegressStats* stats) {
  if (cases.empty() || engines.size() < 2) {
    throw std::invalid_argument("RunCases: cases and at least two engines");
  }
  Batch batch(engines, cases);
  const std::size_t lanes = cases.size();
  std::vector<Genome> genomes;
  int growth_cap = 0, signal_steps = 0;
  LaneInject clamp;
  for (const RegressCase& c : cases) {
    genomes.push_back(c.genome);
    clamp.push_back(c.clamp);
    growth_cap = std::max(growth_cap, c.growth_steps);
    signal_steps = std::max(signal_steps, c.signal_steps());
  }
  if (stats) stats->cases += static_cast<long>(lanes);
  Divergence d;
  batch.Each([&](Engine& e) { e.LoadLanes(genomes); });
  if (batch.Compare("load", 0, 0, stats, &d)) return d;
  int grown = 0;
  while (grown < growth_cap) {
    bool changed = false;
    batch.Each([&](Engine& e) { changed = e.Grow() || changed; });
    ++grown;
    if (batch.Compare("growth", grown, grown, stats, &d)) return d;
    if (!changed) break;
  }
  batch.Each([&](Engine& e) { e.SetClampLanes(clamp); });
  LaneInject inject(lanes);
  for (int s = 0; s < signal_steps; ++s) {
    for (std::size_t l = 0; l < lanes; ++l) {
      inject[l] = s < cases[l].signal_steps() ? cases[l].inject[static_cast<std::size_t>(s)]
                                              : std::vector<int>();
    }
    batch.Each([&](Engine& e) { e.SignalLanes(inject, 1); });
    if (batch.Compare("signal", s, grown, stats, &d)) return d;
  }
  return std::nullopt;
}

namespace {

std::string Word(CellWord w) {
  return Printf("%s gate %s sig %d counter %d", CellTypeName(CellTypeOf(w)),
                DirectionName(CellGateOf(w) % kDirections), CellSigOf(w), CellAccOf(w));
}

// The directions whose bit is set in a gene's mask (a NEURON's excitatory inputs, a tree
// cell's growth directions).
std::string MaskDirs(int mask) {
  std::string out;
  for (int d = 0; d < kDirections; ++d) {
    if ((mask >> d) & 1) out += std::string(out.empty() ? "" : " ") + DirectionName(d);
  }
  return out.empty() ? "none" : out;
}

// A cell of the state before the step, with its gene's mask (for the growth signals).
struct Seen {
  int type, gate, mask;
};

}  // namespace

std::string Explain(const Divergence& d, const RegressCase& c,
                    const std::vector<RegressEngine>& engines) {
  const Size& size = c.machine.size;
  std::string out =
      (c.index >= 0
           ? Printf("case %ld of seed %llu", c.index, static_cast<unsigned long long>(c.seed))
           : std::string("the case from files")) +
      Printf(": %s, threshold %d, dendrite %s, %zu clamped cells\n", size.str().c_str(),
             c.machine.threshold, DendriteName(c.machine.dendrite), c.clamp.size());
  const int x = d.cell % size.x, y = d.cell / size.x % size.y, z = d.cell / (size.x * size.y);
  const std::string where =
      d.phase == "load" ? "after loading (step 0)"
      : d.phase == "growth"
          ? Printf("after growth step %d", d.step)
          : Printf("after signaling step %d (growth took %d steps)", d.step, d.growth_steps);
  out += Printf("first divergence %s: cell %d (x %d, y %d, z %d); %d cell(s) differ\n",
                where.c_str(), d.cell, x, y, z, d.cells);
  const char* fields[] = {"type", "gate", "signal", "counter"};
  std::string head = Printf("  %-8s", "field");
  for (const RegressEngine& e : engines) head += Printf(" %-10s", e.name.c_str());
  head.erase(head.find_last_not_of(' ') + 1);
  out += head + "\n";
  for (int f = 0; f < 4; ++f) {
    auto field = [f](CellWord w) {
      return f == 0 ? CellTypeOf(w) : f == 1 ? CellGateOf(w) : f == 2 ? CellSigOf(w) : CellAccOf(w);
    };
    std::string row = Printf("  %-8s", fields[f]);
    bool differs = false;
    for (CellWord w : d.values) {
      const std::string v = f == 0   ? CellTypeName(CellTypeOf(w))
                            : f == 1 ? DirectionName(CellGateOf(w) % kDirections)
                                     : std::to_string(field(w));
      row += Printf(" %-10s", v.c_str());
      differs = differs || field(w) != field(d.values[0]);
    }
    if (!differs) row.erase(row.find_last_not_of(' ') + 1);
    out += row + (differs ? "  <- differs" : "") + "\n";
  }
  if (d.phase == "load" || d.before.empty()) {
    const std::uint8_t g = c.genome.genes[static_cast<std::size_t>(d.cell)];
    out += Printf("  its gene 0x%02x: mask %d, seed field %d (spec section 4: step 0)\n", g,
                  GeneMask(g), GeneSeed(g));
    return out;
  }
  const std::vector<CellWord>& s = d.before;
  auto seen = [&](int i) {
    const CellWord w = s[static_cast<std::size_t>(i)];
    return Seen{CellTypeOf(w), CellGateOf(w),
                GeneMask(c.genome.genes[static_cast<std::size_t>(i)])};
  };
  const bool signal = d.phase == "signal";
  const std::vector<int> none;
  const std::vector<int>& inject = signal ? c.inject[static_cast<std::size_t>(d.step)] : none;
  const bool injected = std::find(inject.begin(), inject.end(), d.cell) != inject.end();
  const bool clamped = std::find(c.clamp.begin(), c.clamp.end(), d.cell) != c.clamp.end();
  const int mask = GeneMask(c.genome.genes[static_cast<std::size_t>(d.cell)]);
  out += Printf("  before the step (%s): %s, gene mask bits %s", engines[0].name.c_str(),
                Word(s[static_cast<std::size_t>(d.cell)]).c_str(), MaskDirs(mask).c_str());
  out += signal ? Printf(", inject %d, clamp %d\n", injected ? 1 : 0, clamped ? 1 : 0) : "\n";
  for (int dir = 0; dir < kDirections; ++dir) {
    const int n = NeighbourOf(size, d.cell, dir);
    if (n < 0) {
      out += Printf("    %s: outside the grid, sends 0\n", DirectionName(dir));
      continue;
    }
    const CellWord w = s[static_cast<std::size_t>(n)];
    const int e = Opp(dir);  // the cell, seen from its neighbour
    std::string sent;
    if (signal) {
      const bool passes = rule::PassesSignal(CellTypeOf(w), CellGateOf(w), e);
      sent = Printf("sends %d (%s)", passes ? CellSigOf(w) : 0,
                    passes ? "it passes its signal this way" : "it passes nothing this way");
    } else {
      const Seen ns = seen(n);
      sent = Printf("sends axon growth %d, dendrite growth %d",
                    rule::SendsAxonGrowth(ns, e) ? 1 : 0, rule::SendsDendriteGrowth(ns, e) ? 1 : 0);
    }
    std::string role;
    const CellWord self = s[static_cast<std::size_t>(d.cell)];
    if (signal && CellTypeOf(self) == kNeuron) {
      role = Axis(dir) == Axis(CellGateOf(self)) ? "; on its axon axis, not an input"
             : ((mask >> dir) & 1)               ? "; an excitatory input"
                                                 : "; an inhibitory input";
    }
    out += Printf("    %s: cell %d %s, %s%s\n", DirectionName(dir), n, Word(w).c_str(),
                  sent.c_str(), role.c_str());
  }
  return out;
}

void TraceCase(const RegressCase& c, const std::string& path) {
  RegressEngine traced = FactoryEngine("verilator");
  traced.make = [path](const MachineParams& m, int lanes) {
    std::unique_ptr<Engine> v = FactoryEngine("verilator").make(m, lanes);
    v->StartTrace(path);
    return v;
  };
  RunCases({traced, FactoryEngine("reference")}, {c}, nullptr);
}

namespace {

bool Diverges(const std::vector<RegressEngine>& engines, const RegressCase& c, Divergence* d,
              int* tries) {
  ++*tries;
  try {
    std::optional<Divergence> got = RunCases(engines, {c}, nullptr);
    if (!got) return false;
    *d = *got;
    return true;
  } catch (const std::invalid_argument&) {
    return false;  // an engine that cannot take the case (a size not built)
  }
}

// The case cut to the steps up to the divergence.
RegressCase CutAfter(RegressCase c, const Divergence& d) {
  if (d.phase == "signal") {
    c.inject.resize(static_cast<std::size_t>(d.step + 1));
    c.growth_steps = d.growth_steps;
  } else {
    c.inject.clear();
    c.clamp.clear();
    c.growth_steps = d.step;
  }
  return c;
}

}  // namespace

RegressCase Shrink(const std::vector<RegressEngine>& engines, RegressCase c, Divergence* d,
                   int* tries) {
  c = CutAfter(c, *d);
  auto accept = [&](const RegressCase& candidate) {
    Divergence got;
    if (!Diverges(engines, candidate, &got, tries)) return false;
    c = CutAfter(candidate, got);
    *d = got;
    return true;
  };
  for (bool progress = true; progress;) {
    progress = false;
    // The grid cut to a box round the diverging cell, the smallest that still diverges.
    for (int r = 1; r <= 3; ++r) {
      const Size& s = c.machine.size;
      const int x = d->cell % s.x, y = d->cell / s.x % s.y, z = d->cell / (s.x * s.y);
      const int x0 = std::max(0, x - r), y0 = std::max(0, y - r), z0 = std::max(0, z - r);
      const Size box{std::min(s.x, x + r + 1) - x0, std::min(s.y, y + r + 1) - y0,
                     std::min(s.z, z + r + 1) - z0};
      if (box == s) break;
      if (accept(Cropped(c, x0, y0, z0, box))) {
        progress = true;
        break;
      }
    }
    // Planes of the grid, from each face.
    for (int axis = 0; axis < 3; ++axis) {
      for (int from_low = 0; from_low < 2; ++from_low) {
        for (;;) {
          Size s = c.machine.size;
          int* side = axis == 0 ? &s.x : axis == 1 ? &s.y : &s.z;
          if (*side == 1) break;
          --*side;
          const int o = from_low ? 1 : 0;
          if (!accept(Cropped(c, axis == 0 ? o : 0, axis == 1 ? o : 0, axis == 2 ? o : 0, s)))
            break;
          progress = true;
        }
      }
    }
    // Inject steps whole, then single inject bits, then clamp bits.
    for (std::size_t s = 0; s < c.inject.size(); ++s) {
      if (c.inject[s].empty()) continue;
      RegressCase t = c;
      t.inject[s].clear();
      progress = accept(t) || progress;
    }
    for (std::size_t s = 0; s < c.inject.size(); ++s) {
      for (std::size_t k = 0; k < c.inject[s].size();) {
        RegressCase t = c;
        t.inject[s].erase(t.inject[s].begin() + static_cast<std::ptrdiff_t>(k));
        if (accept(t)) {
          progress = true;
        } else {
          ++k;
        }
      }
    }
    for (std::size_t k = 0; k < c.clamp.size();) {
      RegressCase t = c;
      t.clamp.erase(t.clamp.begin() + static_cast<std::ptrdiff_t>(k));
      if (accept(t)) {
        progress = true;
      } else {
        ++k;
      }
    }
    // Genes to empty cells, one at a time, then the bits of those left.
    for (std::size_t i = 0; i < c.genome.genes.size(); ++i) {
      if (c.genome.genes[i] == 0) continue;
      RegressCase t = c;
      t.genome.genes[i] = 0;
      progress = accept(t) || progress;
    }
    for (std::size_t i = 0; i < c.genome.genes.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        if (((c.genome.genes[i] >> bit) & 1) == 0) continue;
        RegressCase t = c;
        t.genome.genes[i] = static_cast<std::uint8_t>(t.genome.genes[i] & ~(1 << bit));
        progress = accept(t) || progress;
      }
    }
  }
  return c;
}

}  // namespace codi
