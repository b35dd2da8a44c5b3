#include "host/io/controller_io.h"

#include <algorithm>
#include <stdexcept>

namespace codi {

namespace {

constexpr int kC = 2;  // face centre coordinate

// Cell of the input face of slot at in-face offsets (u, v) from its centre.
int FaceCell(int slot, int u, int v) {
  const Size& s = kControllerSize;
  switch (kInputSensors[static_cast<std::size_t>(slot)]) {
    case 0:
      return s.index(0, kC + u, kC + v);
    case 5:
      return s.index(s.x - 1, kC + u, kC + v);
    case 2:
      return s.index(kC + u, 0, kC + v);
    default:  // 3
      return s.index(kC + u, s.y - 1, kC + v);
  }
}

InputCells MakeInputCells() {
  InputCells in;
  struct Face {
    int cell, slot, dist;
  };
  std::vector<Face> faces;
  for (int slot = 0; slot < 4; ++slot) {
    for (int u = -1; u <= 1; ++u) {
      for (int v = -1; v <= 1; ++v)
        faces.push_back({FaceCell(slot, u, v), slot, (u != 0) + (v != 0)});
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return a.cell < b.cell; });
  for (const Face& f : faces) {
    const int k = static_cast<int>(in.cells.size());
    in.cells.push_back(f.cell);
    for (int level = 1; level <= 3; ++level) {
      if (f.dist < level) in.region[f.slot][level].push_back(k);
    }
  }
  return in;
}

}  // namespace

const InputCells& Inputs() {
  static const InputCells inputs = MakeInputCells();
  return inputs;
}

int ScaleSensor(int v) { return 32 - (v >> 5); }

int RegionLevel(int scaled) { return scaled <= 10 ? 1 : (scaled <= 21 ? 2 : 3); }

std::vector<int> RegionCells(int slot, int level) {
  std::vector<int> out;
  for (int k : Inputs().region[slot][level])
    out.push_back(Inputs().cells[static_cast<std::size_t>(k)]);
  return out;
}

int InputCentre(int slot) { return FaceCell(slot, 0, 0); }
int LeftOutput() { return kControllerSize.index(kC, kC, kControllerSize.z - 1); }
int RightOutput() { return kControllerSize.index(kC, kC, 0); }

Genome ForceIoNeurons(const Genome& genome) {
  if (genome.size != kControllerSize) {
    throw std::invalid_argument("the controller module is " + kControllerSize.str() +
                                ", the genome is " + genome.size.str());
  }
  Genome g = genome;
  auto force = [&g](int cell, int axis) {
    std::uint8_t& gene = g.genes[static_cast<std::size_t>(cell)];
    gene = static_cast<std::uint8_t>((gene & 63) | ((axis + 1) << 6));
  };
  for (int slot = 0; slot < 4; ++slot) {
    const int sensor = kInputSensors[static_cast<std::size_t>(slot)];
    force(InputCentre(slot), sensor == 0 || sensor == 5 ? 0 : 1);
  }
  force(LeftOutput(), 2);
  force(RightOutput(), 2);
  return g;
}

int MotorSpeed(CellWord output) {
  const int acc = CellAccOf(output);
  return acc > 0 ? 5 : (acc < 0 ? -5 : 0);
}

const char* EpisodeEndName(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kCrash:
      return "crash";
    case EpisodeEnd::kLap:
      return "lap";
    case EpisodeEnd::kStall:
      return "stall";
    default:
      return "sample-limit";
  }
}

void EpisodeTrace::Grown(const std::vector<int>& cells) {
  *this = EpisodeTrace();
  neurons = cells;
}

void EpisodeTrace::Sample(const SampleRecord& r) {
  poses.push_back(r.pose);
  scaled.push_back(r.scaled);
  acc.push_back(r.acc);
  outputs.push_back(r.outputs);
  speeds.push_back(r.speeds);
}

void EpisodeTrace::Ended(const robot::Pose& pose) { poses.push_back(pose); }

}  // namespace codi
