// evolve_options.h: the parameters of an evolution run, and every option of codi evolve and
// codi replay, declared once, with its default (EvolutionParams' initializer), range and help
// text. The one table parses the command
// line, writes and reads params.txt, and prints --help. Anything unknown, repeated, out of range
// or overflowing is rejected with the key (and the file's line) named.
#ifndef CODI_HOST_EVOLVE_OPTIONS_H_
#define CODI_HOST_EVOLVE_OPTIONS_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host/io/controller_io.h"
#include "robot/random_world.h"
#include "sim/engine_types.h"

namespace codi {

// The bundled default world (worlds/default.world of the source tree).
extern const char* const kDefaultWorld;

// How a genome's fitness on several worlds becomes one number.
enum class Aggregate { kMean, kMin };

struct EvolutionParams {
  // The worlds every genome is evaluated on (at least one; params.txt: one "world" line each).
  std::vector<std::string> worlds = {kDefaultWorld};
  // Random arenas (robot/random_world.h) added to the worlds, drawn from the seed; a new set
  // of them, and of the trials' start poses and noise, every random_every generations (0: one
  // set for the whole run).
  int random_worlds = 0;
  int random_every = 0;
  // The corridor widths and sizes of the random arenas, training and validation (the shape is
  // arena k's, k mod 4).
  robot::RandomWorldOptions arenas;
  // A validation set (0: none): the world files and this many random arenas of their own,
  // drawn once from the seed and never trained on, `trials` trials each with start poses and
  // noise of their own. Each generation then also runs its elite (the previous generation's
  // best `elite` genomes, carried unchanged) on the validation set in the same batch; the
  // run's best genome is the one with the highest validation fitness (same aggregate), and
  // the run stops when one laps every validation episode, not at training fitness 1.0.
  int validation_worlds = 0;
  // The fitness: per world the mean over the trials, then over the worlds their mean (the
  // default: every world counts, and a genome improves by lapping one more world) or their
  // minimum (only the worst world counts).
  Aggregate aggregate = Aggregate::kMean;
  int population = 100;  // genomes per island
  // The island model: islands populations of `population` genomes evolve side by side, each
  // from its own stream of the seed (island 0 from the run's own, so that one island is the
  // plain GA); every migrate_every generations each island's `migrants` best replace the last
  // children of the next island in a ring. All islands meet the same worlds and trials.
  int islands = 1;
  int migrate_every = 10;
  int migrants = 1;
  int generations = 100;
  std::uint64_t seed = 1;
  double density = 0.1;    // neuron-seed probability per cell, initial genomes and mutation
  double mutation = 0.02;  // probability per cell of a mutation
  double crossover = 0.9;  // probability that a child is a two-point crossover of two parents
  int tournament = 3;
  int elite = 2;
  int trials = 1;
  EpisodeParams episode;
  int threshold = kDefaultThreshold;
  Dendrite dendrite = Dendrite::kXor;
  std::string engine = "packed";
  int threads = 2;
  bool keep_going = false;  // run every generation even after fitness 1.0
};

// Throws std::invalid_argument with a one-line reason unless every parameter is in its range
// (the table's) and they fit together (tournament and elite within the population, migrants
// within the children, the lanes of a generation within kMaxLanes, no world given twice).
void CheckParams(const EvolutionParams& p);

struct ParamOption {
  std::string name;   // the flag without "--", and the key in params.txt
  std::string value;  // the value's name in --help; "" for a flag that takes no value
  std::string help;   // one line, with the range
  bool replay;        // codi replay takes it as well
  // The value as params.txt holds it, and back (throws InputError "expected ...").
  std::function<std::string(const EvolutionParams&)> format;
  std::function<void(EvolutionParams&, const std::string&)> parse;
  bool quoted = false;    // params.txt holds the value in quotes (a path)
  bool optional = false;  // a key added after params.txt files were first written: a file
                          // without it means the default
  // A list (world): one params.txt line or flag per value, in order. format gives the values
  // one per line; parse appends one; clear empties the list before the first.
  bool repeatable = false;
  std::function<void(EvolutionParams&)> clear = nullptr;
};

// The table, in params.txt order.
const std::vector<ParamOption>& ParamOptions();
// The values of option o in p: one, or a repeatable option's list.
std::vector<std::string> OptionValues(const ParamOption& o, const EvolutionParams& p);
// The number of worlds a genome meets in a generation: the files and the random arenas.
int WorldCount(const EvolutionParams& p);
// The validation set's worlds: the files and the validation arenas (0 without validation).
int ValidationWorldCount(const EvolutionParams& p);
// The lanes of one generation's batch: islands x population x trials x worlds, then islands x
// elite x trials x validation worlds.
long GenerationLaneCount(const EvolutionParams& p);

// params.txt: "codi-evolve 1", then one "key value" line per option (strings quoted).
std::string FormatParams(const EvolutionParams& p);
// Throws InputError "NAME:LINE: ..." for a missing header, an unknown, repeated or missing
// key, a bad value, or parameters that do not fit together (CheckParams).
EvolutionParams ParseParams(const std::string& text, const std::string& name);

}  // namespace codi

#endif  // CODI_HOST_EVOLVE_OPTIONS_H_
