// codi analyze: the network a genome grows into, read exactly from the grown state, with the
// seed paper's roles (Fig. 3) for a robot controller.
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/network.h"
#include "common/files.h"
#include "common/printf.h"
#include "format/text_format.h"
#include "host/cli.h"
#include "host/commands.h"
#include "host/controller.h"
#include "sim/engine_factory.h"

extern char** environ;

namespace codi {

namespace {

const char kHelp[] =
    R"(usage: codi analyze --genome G [--robot] [--threshold T] [--dendrite xor|or]
                    [--engine E] [--out DIR]

Grows genome G and reads its network from the grown state: every neuron (numbered
1.. in cell-index order) with its axon and dendrite trees, and every link A -> B: the
face of B it enters, its sign (B's sign bit for that face) and its delays, one per
path, in signaling steps from A firing to the spike counting in B's sum, with what
arrives per delay under the dendrite mode (XOR cancels equal-delay paths in pairs).
With --robot (a 5x5x5 controller, spec section 8; the I/O neurons are forced as in
an episode) every neuron gets a role: input (a neuron in a sensor's input region,
and which sensor), output (which wheel), hidden (on a path of links from an input
to an output) or dummy (on none). Writes DIR/network.json, DIR/network.dot and
DIR/network.svg (Graphviz: inputs left, outputs right, dummies grey, inhibitory
links dotted, excitatory solid, delays on the edges) and prints a summary.

)";

struct Role {
  std::string name = "neuron";  // input, output, hidden, dummy, or neuron without --robot
  int sensor = -1;
  std::string motor;
};

std::vector<Role> Roles(const Network& net) {
  std::vector<Role> roles(net.neurons.size());
  std::vector<int> inputs, outputs;
  for (std::size_t k = 0; k < net.neurons.size(); ++k) {
    const int cell = net.neurons[k].cell;
    Role& r = roles[k];
    for (int slot = 0; slot < 4; ++slot) {
      for (int c : RegionCells(slot, 3)) {
        if (c == cell) r.sensor = kInputSensors[static_cast<std::size_t>(slot)];
      }
    }
    if (r.sensor >= 0) {
      r.name = "input";
      inputs.push_back(net.neurons[k].id);
    } else if (cell == LeftOutput() || cell == RightOutput()) {
      r.name = "output";
      r.motor = cell == LeftOutput() ? "left" : "right";
      outputs.push_back(net.neurons[k].id);
    }
  }
  const std::vector<bool> on = OnPaths(net, inputs, outputs);
  for (std::size_t k = 0; k < roles.size(); ++k) {
    if (roles[k].name == "neuron") roles[k].name = on[k] ? "hidden" : "dummy";
  }
  return roles;
}

std::string Dot(const Network& net, const std::vector<Role>& roles, bool robot) {
  std::string s =
      "digraph network {\n  rankdir=LR;\n  node [shape=circle, fontname=\"Helvetica\"];\n"
      "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  std::string ins, outs;
  for (std::size_t k = 0; k < net.neurons.size(); ++k) {
    const NeuronInfo& n = net.neurons[k];
    const Role& r = roles[k];
    const int c = n.cell;
    std::string label = std::to_string(n.id) + "\\n(" + std::to_string(c % net.size.x) + "," +
                        std::to_string(c / net.size.x % net.size.y) + "," +
                        std::to_string(c / (net.size.x * net.size.y)) + ")";
    if (r.name == "input") label += "\\nsensor " + std::to_string(r.sensor);
    if (r.name == "output") label += "\\n" + r.motor + " wheel";
    std::string style;
    if (r.name == "dummy") style = ", style=filled, fillcolor=\"#dddddd\", fontcolor=\"#777777\"";
    if (r.name == "input") style = ", style=filled, fillcolor=\"#cfe8ff\"";
    if (r.name == "output") style = ", style=filled, fillcolor=\"#ffe0c0\", shape=doublecircle";
    s += "  n" + std::to_string(n.id) + " [label=\"" + label + "\"" + style + "];\n";
    if (r.name == "input") ins += " n" + std::to_string(n.id) + ";";
    if (r.name == "output") outs += " n" + std::to_string(n.id) + ";";
  }
  if (robot) {
    s += "  { rank=source;" + ins + " }\n  { rank=sink;" + outs + " }\n";
  }
  for (const Link& l : net.links) {
    std::string delays;
    for (const auto& [d, spikes] : l.net) {
      delays += (delays.empty() ? "" : ",") + std::to_string(d) + (spikes ? "" : "(x)");
    }
    s += "  n" + std::to_string(l.from) + " -> n" + std::to_string(l.to) + " [label=\"" +
         FaceName(l.face) + " " + delays + "\", style=" + (l.sign > 0 ? "solid" : "dotted") +
         (l.sign > 0 ? ", color=\"#1f77b4\"" : ", color=\"#d62728\"") + "];\n";
  }
  s += "  labelloc=t;\n  label=\"solid blue: excitatory, dotted red: inhibitory; edge labels: "
       "face of the target, delays in steps, (x) cancelled\";\n}\n";
  return s;
}

// Runs Graphviz dot on in, writing out atomically.
void RunDot(const std::string& in, const std::string& out) {
  const std::string tmp = TempPathFor(out);
  std::vector<std::string> argv = {"dot", "-Tsvg", in, "-o", tmp};
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "dot", nullptr, nullptr, args.data(), environ) != 0) {
    throw std::runtime_error("cannot run Graphviz 'dot' (apt-get install graphviz)");
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(out + ": Graphviz 'dot' failed on " + in);
  }
}

struct AnalyzeOptions {
  bool help = false, robot = false;
  std::string genome, engine, dir;
  MachineParams params;
};

AnalyzeOptions ParseAnalyze(const std::vector<std::string>& words) {
  Args args(
      words,
      {{"genome", 1}, {"robot", 0}, {"threshold", 1}, {"dendrite", 1}, {"engine", 1}, {"out", 1}});
  AnalyzeOptions o;
  o.help = args.help();
  if (o.help) return o;
  args.require("genome");
  o.robot = args.has("robot");
  o.genome = args.get("genome", "");
  o.engine = args.choice("engine", args.get("engine", "reference"), EngineNames());
  o.params.threshold =
      static_cast<int>(args.integer("threshold", args.get("threshold", "2"), 0, 6));
  o.params.dendrite = DendriteFlag(args, Dendrite::kXor);
  o.dir = args.get("out", "out/analyze");
  return o;
}

}  // namespace

void CheckAnalyzeCommandLine(const std::vector<std::string>& words) { ParseAnalyze(words); }

int AnalyzeCommand(const std::vector<std::string>& words) {
  const AnalyzeOptions o = ParseAnalyze(words);
  if (o.help) {
    std::cout << kHelp;
    return 0;
  }
  Genome genome = ReadGenomeFile(o.genome);
  if (o.robot) {
    if (genome.size != kControllerSize) {
      throw InputError(o.genome + ": --robot takes a " + kControllerSize.str() +
                       " controller, this genome is " + genome.size.str());
    }
    genome = ForceIoNeurons(genome);
  }
  MachineParams p = o.params;
  p.size = genome.size;
  auto engine = MakeEngine(o.engine, p);
  engine->Load(genome);
  for (int step = 0; engine->Grow(); ++step) {
    if (step > genome.size.cells()) throw std::logic_error("growth did not complete");
  }
  const Network net = ExtractNetwork(engine->Dump(), genome, p.dendrite);
  std::vector<Role> roles(net.neurons.size());
  if (o.robot) roles = Roles(net);
  std::vector<std::string> extra;
  for (const Role& r : roles) {
    std::string e = "\"role\":\"" + r.name + "\"";
    if (r.sensor >= 0) e += ",\"sensor\":" + std::to_string(r.sensor);
    if (!r.motor.empty()) e += ",\"motor\":\"" + r.motor + "\"";
    extra.push_back(e);
  }
  std::filesystem::create_directories(o.dir);
  WriteFileAtomic(o.dir + "/network.json", NetworkJson(net, extra));
  WriteFileAtomic(o.dir + "/network.dot", Dot(net, roles, o.robot));
  RunDot(o.dir + "/network.dot", o.dir + "/network.svg");

  int excitatory = 0;
  for (const Link& l : net.links) excitatory += l.sign > 0;
  std::printf("%zu neurons, %zu links (%d excitatory, %zu inhibitory)\n", net.neurons.size(),
              net.links.size(), excitatory,
              net.links.size() - static_cast<std::size_t>(excitatory));
  if (o.robot) {
    for (const char* role : {"input", "output", "hidden", "dummy"}) {
      std::string line;
      for (std::size_t k = 0; k < roles.size(); ++k) {
        if (roles[k].name != role) continue;
        line += " " + std::to_string(net.neurons[k].id);
        if (roles[k].sensor >= 0) line += " (sensor " + std::to_string(roles[k].sensor) + ")";
        if (!roles[k].motor.empty()) line += " (" + roles[k].motor + " wheel)";
      }
      std::printf("%s:%s\n", role, line.empty() ? " none" : line.c_str());
    }
  }
  std::printf("network in %s/ (network.json, network.dot, network.svg)\n", o.dir.c_str());
  return 0;
}

}  // namespace codi
