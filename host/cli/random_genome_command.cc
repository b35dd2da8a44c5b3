#include <iostream>

#include "common/files.h"
#include "format/random_genome.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"

namespace codi {

namespace {
const char kHelpHead[] =
    R"(usage: codi random-genome --size X Y Z --seed N [--neuron-density P] [--out FILE]

Writes a random genome (spec section 9 format) to FILE, or to standard output.
Each cell gets a uniform random 6-bit growth mask; with probability P it is also a
neuron seed with a uniform random axis. The same size, seed and density always give
the same genome.

)";

const OptionTable& RandomGenomeOptionTable() {
  static const OptionTable table({
      Required(IntegerOption("size", "X Y Z", 1, kMaxDim, "", "grid size", 3)),
      Required(SeedOption("seed", "", "seed of the generator")),
      RealOption("neuron-density", "P", 0, 1, "0.05", "probability that a cell is a neuron seed"),
      TextOption("out", "FILE", "output file, written atomically (default: standard output)"),
  });
  return table;
}

struct RandomGenomeOptions {
  bool help = false;
  Size size;
  std::uint64_t seed = 0;
  double density = 0.05;
  std::string out;
};

RandomGenomeOptions ParseRandomGenome(const std::vector<std::string>& words) {
  const OptionTable& t = RandomGenomeOptionTable();
  const Args args = t.Parse(words);
  RandomGenomeOptions o;
  o.help = args.help();
  if (o.help) return o;
  o.size = Size{static_cast<int>(t.Integer(args, "size", 0)),
                static_cast<int>(t.Integer(args, "size", 1)),
                static_cast<int>(t.Integer(args, "size", 2))};
  o.seed = t.Seed(args, "seed");
  o.density = t.Real(args, "neuron-density");
  o.out = t.Text(args, "out");
  return o;
}

}  // namespace

void CheckRandomGenomeCommandLine(const std::vector<std::string>& words) {
  ParseRandomGenome(words);
}

int RandomGenomeCommand(const std::vector<std::string>& words) {
  const RandomGenomeOptions o = ParseRandomGenome(words);
  if (o.help) {
    std::cout << kHelpHead << RandomGenomeOptionTable().Help();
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
