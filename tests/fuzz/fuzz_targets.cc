#include "tests/fuzz/fuzz_targets.h"

#include <cstdio>
#include <cstdlib>

#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/ga/checkpoint.h"
#include "host/ga/evolve_options.h"
#include "robot/khepera.h"
#include "robot/svg.h"
#include "robot/world.h"

namespace codi {

namespace {

std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A round trip that does not hold is a finding.
void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: %s does not hold\n", what);
    std::abort();
  }
}

}  // namespace

void FuzzGenome(const std::uint8_t* data, std::size_t size) {
  try {
    const Genome g = ParseGenome(Text(data, size), "fuzz");
    const Genome back = ParseGenome(FormatGenome(g), "again");
    Require(back.size == g.size && back.genes == g.genes, "genome round trip");
  } catch (const InputError&) {
  }
}

void FuzzState(const std::uint8_t* data, std::size_t size) {
  try {
    const StateDump d = ParseStateDump(Text(data, size), "fuzz");
    const StateDump back = ParseStateDump(FormatStateDump(d), "again");
    Require(back.size == d.size && back.cells == d.cells, "state round trip");
  } catch (const InputError&) {
  }
}

void FuzzInject(const std::uint8_t* data, std::size_t size) {
  try {
    const InjectSchedule s = ParseInjectSchedule(Text(data, size), "fuzz");
    const InjectSchedule back = ParseInjectSchedule(FormatInjectSchedule(s), "again");
    Require(FormatInjectSchedule(back) == FormatInjectSchedule(s), "inject round trip");
  } catch (const InputError&) {
  }
}

void FuzzClamp(const std::uint8_t* data, std::size_t size) {
  try {
    const ClampList c = ParseClampList(Text(data, size), "fuzz");
    const ClampList back = ParseClampList(FormatClampList(c), "again");
    Require(back.cells == c.cells && back.size == c.size, "clamp round trip");
  } catch (const InputError&) {
  }
}

void FuzzWorld(const std::uint8_t* data, std::size_t size) {
  try {
    const robot::World w = robot::ParseWorld(Text(data, size), "fuzz");
    // What an episode does with a world: sensors, moves, fitness, the picture.
    robot::Pose pose = w.start();
    robot::LapFitness fitness(w.centre(), pose.p);
    std::vector<robot::Pose> path{pose};
    int readings[robot::kSensorCount];
    const int all[robot::kSensorCount] = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int step = 0; step < 40; ++step) {
      robot::ReadSensors(w, pose, all, robot::kSensorCount, readings, nullptr);
      for (int r : readings) Require(r >= 0 && r <= 1023, "sensor range");
      if (robot::Move(w, &pose, 5 - step % 7, 5, nullptr)) break;
      fitness.Update(pose.p);
      path.push_back(pose);
    }
    Require(fitness.fitness() >= 0 && fitness.fitness() <= 1, "fitness range");
    Require(!robot::TrajectorySvg(w, path, false).empty(), "a picture");
  } catch (const InputError&) {
  }
}

void FuzzParams(const std::uint8_t* data, std::size_t size) {
  try {
    const EvolutionParams p = ParseParams(Text(data, size), "fuzz");
    const std::string text = FormatParams(p);
    Require(FormatParams(ParseParams(text, "again")) == text, "params round trip");
  } catch (const InputError&) {
  }
}

void FuzzCheckpoint(const std::uint8_t* data, std::size_t size) {
  // Every shape of log line: one world or three, without and with a validation set.
  for (int worlds : {1, 3}) {
    for (bool validation : {false, true}) {
      try {
        const RunState s = ParseCheckpoint(Text(data, size), "fuzz", 2, worlds, validation);
        const std::string text = FormatCheckpoint(s);
        Require(FormatCheckpoint(ParseCheckpoint(text, "again", 2, worlds, validation)) == text,
                "checkpoint round trip");
      } catch (const InputError&) {
      }
    }
  }
}

void FuzzSweep(const std::uint8_t* data, std::size_t size) {
  try {
    const std::vector<std::uint64_t> seeds = ParseSweepFile(Text(data, size), "fuzz");
    Require(!seeds.empty() && seeds.size() <= 64, "sweep seed count");
    for (std::size_t k = 1; k < seeds.size(); ++k) Require(seeds[k] == seeds[k - 1] + 1, "seeds");
  } catch (const InputError&) {
  }
}

void FuzzCli(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words;
  std::string word;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      words.push_back(word);
      word.clear();
    } else {
      word += static_cast<char>(data[i]);
    }
  }
  words.push_back(word);
  const std::string cmd = words[0];
  words.erase(words.begin());
  try {
    if (const Command* c = FindCommand(cmd)) c->check(words);
  } catch (const UsageError&) {
  } catch (const std::invalid_argument&) {
  }
}

const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> kTargets = {
      {"genome", FuzzGenome},         {"state", FuzzState}, {"inject", FuzzInject},
      {"clamp", FuzzClamp},           {"world", FuzzWorld}, {"params", FuzzParams},
      {"checkpoint", FuzzCheckpoint}, {"sweep", FuzzSweep}, {"cli", FuzzCli},
  };
  return kTargets;
}

}  // namespace codi
