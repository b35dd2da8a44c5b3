#include "host/cli/engines.h"

#include <stdexcept>

#include "host/ga/run_setup.h"
#include "sim/engine_factory.h"

namespace codi {

std::unique_ptr<Engine> ControllerEngine(const EvolutionParams& p) {
  EngineOptions lanes_of_trials;
  lanes_of_trials.lanes = p.trials;
  return MakeEngine(p.engine, ControllerMachine(p), lanes_of_trials);
}

std::unique_ptr<Engine> GrownEngine(const std::string& engine, const EvolutionParams& p,
                                    const Genome& genome) {
  MachineParams m;
  m.size = genome.size;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  auto e = MakeEngine(engine, m);
  e->Load(genome);
  // Every step but the last turns some BLANK cell into another type.
  if (!e->GrowUntilStable(genome.size.cells() + 1)) {
    throw std::logic_error("growth did not complete");
  }
  return e;
}

}  // namespace codi
