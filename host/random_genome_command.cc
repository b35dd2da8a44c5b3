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
}  // namespace

int RandomGenomeCommand(const std::vector<std::string>& words) {
  Args args(words, {{"size", 3}, {"seed", 1}, {"neuron-density", 1}, {"out", 1}});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  args.require("size");
  args.require("seed");
  const auto& dims = args.all("size");
  Size size{static_cast<int>(args.integer("size", dims[0], 1, kMaxDim)),
            static_cast<int>(args.integer("size", dims[1], 1, kMaxDim)),
            static_cast<int>(args.integer("size", dims[2], 1, kMaxDim))};
  const std::uint64_t seed = args.seed("seed", args.get("seed", ""));
  const double density = args.real("neuron-density", args.get("neuron-density", "0.05"), 0, 1);
  const std::string text = FormatGenome(RandomGenome(size, seed, density));
  if (args.has("out")) {
    WriteFileAtomic(args.get("out", ""), text);
  } else {
    std::cout << text;
  }
  return 0;
}

}  // namespace codi
