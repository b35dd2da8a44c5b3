// codi world: random arenas (closed corridor loops), and the loop check of any world file.
#include <cstdio>
#include <iostream>
#include <string>

#include "common/files.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "robot/random_world.h"
#include "robot/svg.h"

namespace codi {

namespace {

const char kWorldHelp[] =
    R"(usage: codi world --random --seed S [--shape SHAPE] [--width-range LO:HI]
                  [--size-range LO:HI] --out W.world [--svg W.svg]
       codi world --check W.world

--random writes a random arena: a closed corridor loop round an island, its outline
a rectangle, a convex polygon (5 to 8 sides), an L or a notched rectangle (the last
two non-convex), turned by a random angle, the corridor the same width all round.
The start is on the loop, heading clockwise; the centre (for the lap fitness) is in
the island. The same seed and options give the same file. --check tells whether a
world has a loop a Khepera can drive round its centre from the start (exit status 1
if not).

)";

const OptionTable& WorldOptionTable() {
  static const OptionTable table({
      SwitchOption("random", "write a random arena"),
      SeedOption("seed", "", "the arena's seed"),
      ChoiceOption("shape", robot::ArenaShapeNames(), "any",
                   "the outline (any: drawn from the seed)"),
      TextOption("width-range", "LO:HI", "corridor width in mm, 80..1000 (default 180:300)"),
      TextOption("size-range", "LO:HI",
                 "each side of the outer wall's box in mm, 300..10000, LO at least 2.5 x the "
                 "widest corridor (default 800:1500)"),
      TextOption("out", "W.world", "the world file, written atomically"),
      TextOption("svg", "W.svg", "also draw it (walls, start, centre)"),
      TextOption("check", "W.world", "check the loop of an existing world"),
  });
  return table;
}

struct WorldOptions {
  bool help = false;
  bool check = false;
  std::string path, svg;
  std::uint64_t seed = 0;
  robot::RandomWorldOptions random;
};

void Range(const Args& args, const std::string& flag, double* lo, double* hi) {
  if (!args.has(flag)) return;
  const std::string text = args.get(flag, "");
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw UsageError("--" + flag + ": expected LO:HI, found '" + text.substr(0, 40) + "'");
  }
  *lo = args.real(flag, text.substr(0, colon), 0, 1e6);
  *hi = args.real(flag, text.substr(colon + 1), 0, 1e6);
}

WorldOptions ParseWorld(const std::vector<std::string>& words) {
  const OptionTable& t = WorldOptionTable();
  const Args args = t.Parse(words);
  WorldOptions o;
  o.help = args.help();
  if (o.help) return o;
  if (args.has("random") == args.has("check")) {
    throw UsageError("expected --random (a new arena) or --check W (see --help)");
  }
  if (args.has("check")) {
    for (const char* f : {"seed", "shape", "width-range", "size-range", "out", "svg"}) {
      if (args.has(f)) throw UsageError(std::string("--") + f + " goes with --random, not --check");
    }
    o.check = true;
    o.path = t.Text(args, "check");
    return o;
  }
  args.require("seed");
  args.require("out");
  o.seed = t.Seed(args, "seed");
  const std::string shape = t.Choice(args, "shape");
  for (std::size_t k = 0; k < robot::ArenaShapeNames().size(); ++k) {
    if (robot::ArenaShapeNames()[k] == shape) o.random.shape = static_cast<robot::ArenaShape>(k);
  }
  Range(args, "width-range", &o.random.width_lo, &o.random.width_hi);
  Range(args, "size-range", &o.random.size_lo, &o.random.size_hi);
  try {
    robot::CheckRandomWorldOptions(o.random);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.get("out", "") == args.get("svg", "")) {
    throw UsageError("--out and --svg name the same file");
  }
  o.path = t.Text(args, "out");
  o.svg = t.Text(args, "svg");
  return o;
}

}  // namespace

void CheckWorldCommandLine(const std::vector<std::string>& words) { ParseWorld(words); }

int WorldCommand(const std::vector<std::string>& words) {
  const WorldOptions o = ParseWorld(words);
  if (o.help) {
    std::cout << kWorldHelp << WorldOptionTable().Help();
    return 0;
  }
  if (o.check) {
    const robot::World world = robot::ReadWorldFile(o.path);
    const bool loop = robot::HasLoop(world);
    std::printf("%s: %s\n", ShownPath(o.path).c_str(),
                loop ? "a loop round the centre from the start"
                     : "no loop round the centre from the start");
    return loop ? 0 : 1;
  }
  // Both outputs checked before the work; both appear, or neither.
  OutputSet outs;
  outs.Reserve(o.path);
  if (!o.svg.empty()) outs.Reserve(o.svg);
  const robot::RandomArena arena = robot::RandomWorld(o.seed, o.random);
  // The text goes through the parser, so a file written is a file every command reads.
  const robot::World world = robot::ParseWorld(arena.text, o.path);
  if (!robot::HasLoop(world)) throw std::logic_error("the random arena has no loop");
  outs.Add(o.path, arena.text);
  if (!o.svg.empty()) outs.Add(o.svg, robot::TrajectorySvg(world, {world.start()}, false));
  outs.Commit();
  std::printf("%s: %s, corridor %.0f mm, %.0f x %.0f mm\n", ShownPath(o.path).c_str(),
              robot::ArenaShapeName(arena.shape), arena.width, world.width(), world.height());
  return 0;
}

}  // namespace codi
