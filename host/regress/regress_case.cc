#include "host/regress/regress_case.h"

#include <map>

#include "common/files.h"
#include "common/random.h"
#include "format/random_genome.h"
#include "format/text_format.h"

namespace codi {

RegressCase DrawCase(const RegressRanges& ranges, std::uint64_t seed, long index) {
  const std::uint64_t batch = static_cast<std::uint64_t>(index / kRegressBatch);
  SplitMix64 machine(DeriveSeed(DeriveSeed(seed, 0), batch));
  RegressCase c;
  c.seed = seed;
  c.index = index;
  c.machine.size = ranges.sizes[machine.below(static_cast<std::uint32_t>(ranges.sizes.size()))];
  c.machine.threshold =
      ranges.threshold_lo + static_cast<int>(machine.below(static_cast<std::uint32_t>(
                                ranges.threshold_hi - ranges.threshold_lo + 1)));
  c.machine.dendrite =
      ranges.dendrites[machine.below(static_cast<std::uint32_t>(ranges.dendrites.size()))];
  const std::uint64_t own = DeriveSeed(DeriveSeed(seed, 1), static_cast<std::uint64_t>(index));
  c.genome = RandomGenome(c.machine.size, DeriveSeed(own, 0), ranges.density);
  c.growth_steps = ranges.growth_steps;
  SplitMix64 rng(DeriveSeed(own, 1));
  const int cells = c.machine.size.cells();
  c.inject.resize(static_cast<std::size_t>(ranges.signal_steps));
  for (std::vector<int>& step : c.inject) {
    for (int i = 0; i < cells; ++i) {
      if (rng.uniform() < ranges.inject_rate) step.push_back(i);
    }
  }
  for (int i = 0; i < cells; ++i) {
    if (rng.uniform() < ranges.clamp_rate) c.clamp.push_back(i);
  }
  return c;
}

RegressCase Cropped(const RegressCase& c, int x0, int y0, int z0, const Size& size) {
  const Size& from = c.machine.size;
  RegressCase out = c;
  out.machine.size = size;
  out.genome.size = size;
  out.genome.genes.assign(static_cast<std::size_t>(size.cells()), 0);
  std::vector<int> map(static_cast<std::size_t>(from.cells()), -1);  // old index -> new
  for (int z = 0; z < size.z; ++z) {
    for (int y = 0; y < size.y; ++y) {
      for (int x = 0; x < size.x; ++x) {
        const int old = from.index(x + x0, y + y0, z + z0), now = size.index(x, y, z);
        map[static_cast<std::size_t>(old)] = now;
        out.genome.genes[static_cast<std::size_t>(now)] =
            c.genome.genes[static_cast<std::size_t>(old)];
      }
    }
  }
  auto remap = [&map](const std::vector<int>& cells) {
    std::vector<int> kept;
    for (int i : cells) {
      if (map[static_cast<std::size_t>(i)] >= 0) kept.push_back(map[static_cast<std::size_t>(i)]);
    }
    return kept;
  };
  for (std::vector<int>& step : out.inject) step = remap(step);
  out.clamp = remap(c.clamp);
  return out;
}

namespace {

// The case's inject schedule in its file format.
std::string FormatCaseInject(const RegressCase& c) {
  InjectSchedule s;
  s.size = c.machine.size;
  for (int step = 0; step < c.signal_steps(); ++step) {
    if (!c.inject[static_cast<std::size_t>(step)].empty()) {
      s.steps[step] = c.inject[static_cast<std::size_t>(step)];
    }
  }
  return FormatInjectSchedule(s);
}

}  // namespace

std::string WriteCaseFiles(const RegressCase& c, const std::string& dir) {
  OutputSet outs;
  outs.Add(dir + "/case.genome", FormatGenome(c.genome));
  outs.Add(dir + "/case.inject", FormatCaseInject(c));
  outs.Add(dir + "/case.clamp", FormatClampList({c.machine.size, c.clamp}));
  outs.Commit();
  return "codi run --genome " + dir + "/case.genome --inject " + dir + "/case.inject --clamp " +
         dir + "/case.clamp --threshold " + std::to_string(c.machine.threshold) + " --dendrite " +
         DendriteName(c.machine.dendrite) + " --grow " + std::to_string(c.growth_steps) +
         " --signal " + std::to_string(c.signal_steps());
}

}  // namespace codi
