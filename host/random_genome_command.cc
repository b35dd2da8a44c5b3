#include <iostream>

#include "common/files.h"
#include "format/random_genome.h"
#include "format/text_format.h"
#include "host/cli.h"
#include "host/commands.h"

namespace codi {

namespace {
const char kHelp[] =
    R"(usage: codi random-genome --size X Y Z --seed N [--neuron-density P] [--out FILE]

Writes a random genome (spec section 9 format) to FILE, or to standard output.
Each cell gets a uniform random 6-bit growth mask; with probability P it is also a
neuron seed with a uniform random axis. The same size, seed and density always give
the same genome.

  --size X Y Z          grid size, each 1..64
  --seed N              seed of the generator, 0..18446744073709551615
  --neuron-density P    probability that a cell is a neuron seed, 0..1 (default 0.05)
  --out FILE            output file, written atomically (default: standard output)
)";

struct RandomGenomeOptions {
  bool help = false;
  Size size;
  std::uint64_t seed = 0;
  double density = 0.05;
  std::string out;
};

RandomGenomeOptions ParseRandomGenome(const std::vector<std::string>& words) {
  Args args(words, {{"size", 3}, {"seed", 1}, {"neuron-density", 1}, {"out", 1}});
  RandomGenomeOptions o;
  o.help = args.help();
  if (o.help) return o;
  args.require("size");
  args.require("seed");
  const auto& dims = args.all("size");
  o.size = Size{static_cast<int>(args.integer("size", dims[0], 1, kMaxDim)),
                static_cast<int>(args.integer("size", dims[1], 1, kMaxDim)),
                static_cast<int>(args.integer("size", dims[2], 1, kMaxDim))};
  o.seed = args.seed("seed", args.get("seed", ""));
  o.density = args.real("neuron-density", args.get("neuron-density", "0.05"), 0, 1);
  o.out = args.get("out", "");
  return o;
}

}  // namespace

void CheckRandomGenomeCommandLine(const std::vector<std::string>& words) {
  ParseRandomGenome(words);
}

int RandomGenomeCommand(const std::vector<std::string>& words) {
  const RandomGenomeOptions o = ParseRandomGenome(words);
  if (o.help) {
    std::cout << kHelp;
    return 0;
  }
  OutputSet outs;
  if (!o.out.empty()) outs.Reserve(o.out);
  const std::string text = FormatGenome(RandomGenome(o.size, o.seed, o.density));
  if (!o.out.empty()) {
    outs.Add(o.out, text);
    outs.Commit();
  } else {
    std::cout << text;
  }
  return 0;
}

}  // namespace codi
