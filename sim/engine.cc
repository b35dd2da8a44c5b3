#include "sim/engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/engine_checks.h"

namespace codi {

void Engine::SignalMasked(const CellLanes& inject, int steps) {
  CheckLaneMasks(inject, lanes());
  const std::size_t words = static_cast<std::size_t>((lanes() + 63) / 64);
  LaneInject lists(static_cast<std::size_t>(lanes()));
  for (std::size_t k = 0; k < inject.cells.size(); ++k) {
    for (int l = 0; l < lanes(); ++l) {
      const std::uint64_t w = inject.masks[k * words + static_cast<std::size_t>(l / 64)];
      if ((w >> (l % 64)) & 1) lists[static_cast<std::size_t>(l)].push_back(inject.cells[k]);
    }
  }
  SignalLanes(lists, steps);
}

void Engine::CellInLanes(int index, std::vector<CellWord>* out) const {
  out->resize(static_cast<std::size_t>(lanes()));
  for (int l = 0; l < lanes(); ++l) (*out)[static_cast<std::size_t>(l)] = LaneCell(l, index);
}

void Engine::SignalGroup(int group, const CellLanes& inject, int steps) {
  if (group != 0) {
    throw std::invalid_argument("lane group " + std::to_string(group) + " out of range (" + name() +
                                " has one group)");
  }
  SignalMasked(inject, steps);
}

void Engine::SignalSteps(int n) {
  const std::vector<int> none;
  for (int i = 0; i < n; ++i) Signal(none);
}

void Engine::CellInGroup(int group, int index, std::vector<CellWord>* out) const {
  const int g = GroupLanes();
  if (group < 0 || g <= 0 || group > (lanes() - 1) / g) {
    throw std::invalid_argument("lane group " + std::to_string(group) + " out of range");
  }
  if (out->size() != static_cast<std::size_t>(lanes())) {
    throw std::invalid_argument("CellInGroup: expected a word for each of the " +
                                std::to_string(lanes()) + " lanes");
  }
  const int end = std::min(lanes(), (group + 1) * g);
  for (int l = group * g; l < end; ++l) (*out)[static_cast<std::size_t>(l)] = LaneCell(l, index);
}

std::vector<CellWord> Engine::Dump(int lane) const {
  const int n = params().size.cells();
  std::vector<CellWord> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = LaneCell(lane, i);
  return out;
}

bool Engine::GrowUntilStable(int max_steps) {
  for (int step = 0; step < max_steps; ++step) {
    if (!Grow()) return true;
  }
  return false;
}

void Engine::RunTasks(int tasks, const std::function<void(int)>& task) {
  for (int i = 0; i < tasks; ++i) task(i);
}

void Engine::StartTrace(const std::string& /*path*/) {
  throw std::invalid_argument("the " + name() +
                              " engine cannot write waveforms (use --engine verilator)");
}

}  // namespace codi
