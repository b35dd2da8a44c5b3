// engines.h: the engines the subcommands that grow or run a module build from a run's
// parameters.
#ifndef CODI_HOST_CLI_ENGINES_H_
#define CODI_HOST_CLI_ENGINES_H_

#include <memory>
#include <string>

#include "format/genome.h"
#include "host/ga/evolve_options.h"
#include "sim/engine.h"

namespace codi {

// An engine of p.engine for controllers (kControllerSize, p's threshold and dendrite mode) with
// one lane per trial (p.trials).
std::unique_ptr<Engine> ControllerEngine(const EvolutionParams& p);

// The named engine (one lane) with the machine parameters of p and the genome's size, the
// genome loaded and grown to completion.
std::unique_ptr<Engine> GrownEngine(const std::string& engine, const EvolutionParams& p,
                                    const Genome& genome);

}  // namespace codi

#endif  // CODI_HOST_CLI_ENGINES_H_
