#include <cstdio>
#include <iostream>

#include "common/files.h"
#include "common/progress.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {
const char kHelpHead[] =
    R"(usage: codi run --genome G [--engine reference|verilator|packed] [--threshold T]
                [--dendrite xor|or] [--grow auto|N] [--signal S] [--inject FILE] [--clamp FILE]
                [--dump OUT] [--vcd OUT.vcd]

Loads genome G into a machine of its size, runs growth, then S signaling steps with
the inject schedule, and writes the state dump (spec section 9) to OUT or standard
output. A one-line summary goes to standard error: growth steps and the count of each
cell type. Every engine gives the same dump for the same inputs.

)";

const OptionTable& RunOptionTable() {
  static const OptionTable table({
      Required(TextOption("genome", "G", "genome file (codi-genome 1)")),
      ChoiceOption("engine", EngineNames(), "reference",
                   "reference (plain C++), verilator (the RTL, cycle-accurate) or packed (bit "
                   "planes, SIMD)"),
      IntegerOption("threshold", "T", 0, kMaxThreshold, std::to_string(kDefaultThreshold),
                    "neuron threshold"),
      ChoiceOption("dendrite", {"xor", "or"}, "xor", "dendrite combine: xor (CoDi-1Bit) or or"),
      TextOption("grow", "auto|N",
                 "auto (default): growth steps until a step changes nothing; N: exactly N "
                 "growth steps, 0..1000000"),
      IntegerOption("signal", "S", 0, 100000000, "0", "signaling steps after growth"),
      TextOption("inject", "FILE",
                 "inject schedule (codi-inject 1), steps counted from 0 after growth; steps at "
                 "or beyond S are not reached"),
      TextOption("clamp", "FILE",
                 "clamp list (codi-clamp 1): cells clamped through the signaling steps"),
      TextOption("dump", "OUT",
                 "write the state dump to OUT atomically (default: standard output)"),
      TextOption("vcd", "OUT.vcd", "with --engine verilator: write a waveform of the whole run"),
  });
  return table;
}

std::string Help() { return kHelpHead + RunOptionTable().Help(); }

struct Summary {
  int grow_steps = 0;
  bool grown = false;
  int counts[4] = {0, 0, 0, 0};
};

struct RunOptions {
  bool help = false;
  std::string engine, genome, inject, clamp, dump, vcd;
  MachineParams params;
  long grow_steps = -1;  // -1: until nothing changes
  long signal_steps = 0;
};

RunOptions ParseRun(const std::vector<std::string>& words) {
  const OptionTable& t = RunOptionTable();
  const Args args = t.Parse(words);
  RunOptions o;
  o.help = args.help();
  if (o.help) return o;
  o.engine = t.Choice(args, "engine");
  o.params.threshold = static_cast<int>(t.Integer(args, "threshold"));
  o.params.dendrite = t.Choice(args, "dendrite") == "or" ? Dendrite::kOr : Dendrite::kXor;
  const std::string grow = args.get("grow", "auto");
  o.grow_steps = grow == "auto" ? -1 : args.integer("grow", grow, 0, 1000000);
  o.signal_steps = t.Integer(args, "signal");
  if (args.has("vcd") && o.engine != "verilator") {
    throw UsageError("--vcd needs --engine verilator");
  }
  o.genome = t.Text(args, "genome");
  o.inject = t.Text(args, "inject");
  o.clamp = t.Text(args, "clamp");
  o.dump = t.Text(args, "dump");
  o.vcd = t.Text(args, "vcd");
  return o;
}

}  // namespace

void CheckRunCommandLine(const std::vector<std::string>& words) { ParseRun(words); }

int RunCommand(const std::vector<std::string>& words) {
  const RunOptions o = ParseRun(words);
  if (o.help) {
    std::cout << Help();
    return 0;
  }
  const std::string engine_name = o.engine;
  MachineParams params = o.params;
  const long grow_steps = o.grow_steps;
  const long signal_steps = o.signal_steps;
  const bool have_vcd = !o.vcd.empty();

  const std::string genome_path = o.genome;
  const Genome genome = ReadGenomeFile(genome_path);
  params.size = genome.size;
  InjectSchedule schedule;
  schedule.size = genome.size;
  if (!o.inject.empty()) {
    const std::string inject_path = o.inject;
    schedule = ReadInjectFile(inject_path);
    if (schedule.size != genome.size) {
      throw FormatError(inject_path + ": size " + schedule.size.str() +
                        " does not match the genome's size " + genome.size.str() + " (" +
                        genome_path + ")");
    }
  }

  ClampList clamp;
  if (!o.clamp.empty()) {
    clamp = ReadClampFile(o.clamp);
    if (clamp.size != genome.size) {
      throw FormatError(o.clamp + ": size " + clamp.size.str() +
                        " does not match the genome's size " + genome.size.str() + " (" +
                        genome_path + ")");
    }
  }

  // The outputs checked before the run; both appear at the end, or neither.
  OutputSet outs;
  if (!o.dump.empty()) outs.Reserve(o.dump);
  std::unique_ptr<Engine> engine = MakeEngine(engine_name, params);
  if (have_vcd) engine->StartTrace(outs.Reserve(o.vcd).write_path());
  Progress progress("codi run", signal_steps);

  Summary summary;
  engine->Load(genome);
  if (grow_steps < 0) {
    const int cap = genome.size.cells() + 1;
    while (!summary.grown && summary.grow_steps < cap) {
      summary.grown = !engine->Grow();
      ++summary.grow_steps;
    }
  } else {
    for (long i = 0; i < grow_steps; ++i) {
      summary.grown = !engine->Grow();
      ++summary.grow_steps;
    }
  }
  if (!clamp.cells.empty()) engine->SetClamp(clamp.cells);
  const std::vector<int> none;
  for (long step = 0; step < signal_steps; ++step) {
    auto it = schedule.steps.find(static_cast<int>(step));
    engine->Signal(it == schedule.steps.end() ? none : it->second);
    progress.Update(step + 1);
  }
  progress.Done();

  StateDump dump{genome.size, engine->Dump()};
  for (CellWord w : dump.cells) ++summary.counts[CellTypeOf(w)];
  engine.reset();  // closes the waveform
  const std::string text = FormatStateDump(dump);
  if (!o.dump.empty()) {
    outs.Add(o.dump, text);
  } else {
    std::cout << text;
  }
  outs.Commit();
  std::cerr << "codi run: " << engine_name << " " << genome.size.str() << ", growth "
            << summary.grow_steps << " steps" << (summary.grown ? " (complete)" : " (not complete)")
            << ", signaling " << signal_steps << " steps; blank " << summary.counts[kBlank]
            << ", neuron " << summary.counts[kNeuron] << ", axon " << summary.counts[kAxon]
            << ", dendrite " << summary.counts[kDendrite] << "\n";
  return 0;
}

}  // namespace codi
