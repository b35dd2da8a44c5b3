// codi analyze: the network a genome grows into, read exactly from the grown state, with the
// seed paper's roles (Fig. 3) for a robot controller.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "analysis/network.h"
#include "common/files.h"
#include "common/printf.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/engines.h"
#include "host/cli/network_roles.h"
#include "host/cli/options.h"
#include "host/episode/episodes.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "host/mpi/ranks.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {

const char kUsage[] =
    R"(usage: codi analyze --genome G [--robot [--lesion]] [--params FILE] [--threshold T]
                    [--dendrite xor|or] [--engine E] [--out DIR] [--draw] [episode options]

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
links dotted, excitatory solid, delays on the edges; a network of more than 200
neurons or 2000 links only with --draw) and prints a summary.
With --lesion it also runs the controller's episode (trial 0 of --params, or the
options below) once intact and once per neuron with that neuron clamped silent
(spec section 7), all in one batch, and ranks the neurons by what their loss
changes: fitness, how far the path strays from the intact one (mean distance over
the intact episode's samples) and the share of samples whose wheel speeds differ.
Dummy neurons change nothing. Writes DIR/lesions.csv.

)";

const OptionTable& AnalyzeOptionTable() {
  static const OptionTable table(
      std::vector<Option>{
          Required(TextOption("genome", "G", "the genome (codi-genome 1)")),
          SwitchOption("robot", "roles of a 5x5x5 controller: input, output, hidden, dummy"),
          SwitchOption("lesion", "with --robot: replay with each neuron clamped in turn"),
          SwitchOption("draw",
                       "draw network.svg however large the network (default: up to 200 neurons "
                       "and 2000 links)"),
          TextOption("params", "FILE", "an evolve run's params.txt (episode and machine options)"),
      } +
      ParamTableOptions(true) +
      std::vector<Option>{TextOption("out", "DIR", "where the files go (default out/analyze)")});
  return table;
}

std::string Help() { return kUsage + AnalyzeOptionTable().Help(); }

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
         DirectionName(l.face) + " " + delays + "\", style=" + (l.sign > 0 ? "solid" : "dotted") +
         (l.sign > 0 ? ", color=\"#1f77b4\"" : ", color=\"#d62728\"") + "];\n";
  }
  s += "  labelloc=t;\n  label=\"solid blue: excitatory, dotted red: inhibitory; edge labels: "
       "face of the target, delays in steps, (x) cancelled\";\n}\n";
  return s;
}

// The path of program name on PATH, or "" (found before fork, so the child only calls
// async-signal-safe functions).
std::string OnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = dirs.substr(at, colon - at);
    const std::string full = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(full.c_str(), X_OK) == 0) return full;
    at = colon + 1;
  }
  return "";
}

// Runs Graphviz dot on the graph text, writing out (an OutputFile's write_path). The text goes
// through a pipe, so dot reads nothing that another output may be; the child dies with codi
// (PR_SET_PDEATHSIG), however codi ends; its messages go to /dev/null, so an error is the one
// line below.
void RunDot(const std::string& graph, const OutputFile& out) {
  const std::string dot = OnPath("dot");
  if (dot.empty()) throw std::runtime_error("cannot run Graphviz 'dot' (apt-get install graphviz)");
  std::fprintf(stderr, "codi analyze: drawing %s with Graphviz\n", ShownPath(out.path()).c_str());
  const std::string target = out.write_path();
  const char* argv[] = {"dot", "-Tsvg", "-o", target.c_str(), nullptr};
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("cannot start Graphviz 'dot': " + std::string(std::strerror(errno)));
  }
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = std::strerror(errno);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    if (null >= 0) ::close(null);
    throw std::runtime_error("cannot start Graphviz 'dot': " + why);
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::signal(SIGPIPE, SIG_DFL);
    ::dup2(pipe_fds[0], 0);
    if (null >= 0) ::dup2(null, 2);
    ::execv(dot.c_str(), const_cast<char* const*>(argv));
    ::_exit(127);
  }
  ::close(pipe_fds[0]);
  if (null >= 0) ::close(null);
  // dot reads its whole input before it writes: the pipe cannot fill both ways. A dot that
  // died early makes the write fail (EPIPE: codi ignores SIGPIPE), and the status says why.
  const char* at = graph.data();
  std::size_t left = graph.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fds[1], at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    at += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(pipe_fds[1]);
  int status = 0;
  pid_t waited = 0;
  while ((waited = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  if (waited != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || left > 0) {
    throw std::runtime_error(ShownPath(out.path()) + ": Graphviz 'dot' failed");
  }
}

// Larger networks are not drawn unless asked (--draw): Graphviz lays them out for minutes.
constexpr std::size_t kMaxDrawnNeurons = 200, kMaxDrawnLinks = 2000;
// The most memory the lesion run's tracks may take (one point per lane and sample).
constexpr double kMaxTrackBytes = 1024.0 * 1024 * 1024;

struct AnalyzeOptions {
  bool help = false, robot = false, lesion = false, draw = false;
  std::string genome, params_file, dir;
};

AnalyzeOptions ParseAnalyze(const std::vector<std::string>& words, Args* args_out) {
  const Args args = AnalyzeOptionTable().Parse(words);
  AnalyzeOptions o;
  o.help = args.help();
  if (o.help) return o;
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);  // each value in its range
  o.robot = args.has("robot");
  o.lesion = args.has("lesion");
  o.draw = args.has("draw");
  if (o.lesion && !o.robot) throw UsageError("--lesion needs --robot");
  o.genome = args.get("genome", "");
  o.params_file = args.get("params", "");
  o.dir = args.get("out", "out/analyze");
  if (args_out) *args_out = args;
  return o;
}

struct Lesion {
  int neuron = 0;  // id; 0: intact
  EpisodeResult result;
  double distance = 0;  // mean distance from the intact path, mm
  double wheels = 0;    // share of the intact samples with other wheel speeds
};

// Throws UsageError unless the lesion run's tracks (every lane's pose and wheels at every
// sample) fit in kMaxTrackBytes.
void CheckLesionMemory(const Network& net, const EvolutionParams& p) {
  const double lanes = 1.0 + static_cast<double>(net.neurons.size());
  const double bytes = lanes * (p.episode.max_samples + 1.0) * sizeof(TrackPoint);
  if (bytes <= kMaxTrackBytes) return;
  const long most = static_cast<long>(kMaxTrackBytes / (lanes * sizeof(TrackPoint))) - 1;
  throw UsageError(
      Printf("--max-samples %d: the lesion run records %.0f lanes' tracks, up to "
             "%.1f GB; at most %ld samples fit in the 1 GiB it may use",
             p.episode.max_samples, lanes, bytes / 1e9, most));
}

// Lesion lane l's record from its result and track, against the intact track.
Lesion Measured(int l, const EpisodeResult& result, const std::vector<TrackPoint>& t,
                const std::vector<TrackPoint>& intact) {
  Lesion les;
  les.neuron = l;
  les.result = result;
  double dist = 0;
  int differ = 0;
  for (std::size_t i = 0; i < intact.size(); ++i) {
    // A lane that ended early stays where it stopped, wheels still.
    const TrackPoint q = i < t.size() ? t[i] : TrackPoint{t.back().pose, {0, 0}};
    dist += (q.pose.p - intact[i].pose.p).norm();
    differ += q.speeds != intact[i].speeds;
  }
  const double n = static_cast<double>(std::max<std::size_t>(intact.size(), 1));
  les.distance = dist / n;
  les.wheels = differ / n;
  return les;
}

// The episode intact (lane 0) and with each neuron clamped (lane k: neuron k), one batch.
// With several ranks each runs its share of the lesions and the intact episode (which every
// share is measured against), and the records are gathered.
std::vector<Lesion> Lesions(Ranks& ranks, const Network& net, const Genome& genome,
                            const robot::World& world, const EvolutionParams& p) {
  const std::size_t lanes = 1 + net.neurons.size();
  const Ranks::Range mine = ranks.Share(lanes);
  std::vector<int> run = {0};  // the lanes this rank runs: the intact one, then its share
  for (std::size_t l = std::max<std::size_t>(mine.first, 1); l < mine.last; ++l) {
    run.push_back(static_cast<int>(l));
  }
  MachineParams m;
  m.size = kControllerSize;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  EngineOptions o;
  o.lanes = static_cast<int>(run.size());
  auto engine = MakeEngine(p.engine, m, o);
  LaneInject clamp(run.size());
  for (std::size_t k = 1; k < run.size(); ++k) {
    clamp[k] = {net.neurons[static_cast<std::size_t>(run[k] - 1)].cell};
  }
  std::vector<std::vector<TrackPoint>> tracks;
  EpisodeExtras extras;
  extras.clamp = &clamp;
  extras.tracks = &tracks;
  const LaneStart start = TrialStarts(world, p.seed, 1)[0];
  const std::vector<EpisodeResult> results =
      RunEpisodes(*engine, std::vector<Genome>(run.size(), genome), world,
                  std::vector<LaneStart>(run.size(), start), p.episode, extras);
  std::vector<Lesion> share;
  for (std::size_t k = mine.first == 0 ? 0 : 1; k < run.size(); ++k) {
    share.push_back(Measured(run[k], results[k], tracks[k], tracks[0]));
  }
  return ranks.AllGather(share, lanes);
}

// The lesions (the intact network first) ranked by how much they change the fitness, printed
// as a table; returns lesions.csv.
std::string LesionTable(const std::vector<Lesion>& lesions, const std::vector<Role>& roles,
                        const EvolutionParams& ep) {
  const Lesion intact = lesions[0];
  std::vector<Lesion> ranked(lesions.begin() + 1, lesions.end());
  std::stable_sort(ranked.begin(), ranked.end(), [&](const Lesion& a, const Lesion& b) {
    const double da = std::fabs(a.result.fitness - intact.result.fitness);
    const double db = std::fabs(b.result.fitness - intact.result.fitness);
    if (da != db) return da > db;
    if (a.distance != b.distance) return a.distance > b.distance;
    return a.wheels > b.wheels;
  });
  std::string csv = "neuron,role,fitness,end,samples,mean_distance_mm,wheels_differ\n";
  std::printf("lesions (world %s): intact fitness %.4f, %s after %d samples\n",
              ep.worlds.front().c_str(), intact.result.fitness, EpisodeEndName(intact.result.end),
              intact.result.samples);
  std::printf("%6s %-7s %8s %-12s %8s %9s %7s\n", "neuron", "role", "fitness", "end", "samples",
              "dist_mm", "wheels");
  for (const Lesion& l : ranked) {
    const std::string& role = roles[static_cast<std::size_t>(l.neuron - 1)].name;
    std::printf("%6d %-7s %8.4f %-12s %8d %9.1f %6.1f%%\n", l.neuron, role.c_str(),
                l.result.fitness, EpisodeEndName(l.result.end), l.result.samples, l.distance,
                100 * l.wheels);
    csv += Printf("%d,%s,%.6f,%s,%d,%.3f,%.6f\n", l.neuron, role.c_str(), l.result.fitness,
                  EpisodeEndName(l.result.end), l.result.samples, l.distance, l.wheels);
  }
  return csv;
}

// The network's files (into outs) and its summary on standard output.
void Describe(const AnalyzeOptions& o, const Network& net, const std::vector<Role>& roles,
              OutputSet* outs_out) {
  OutputSet& outs = *outs_out;
  std::vector<nlohmann::ordered_json> extra;
  for (const Role& r : roles) {
    nlohmann::ordered_json e;
    e["role"] = r.name;
    if (r.sensor >= 0) e["sensor"] = r.sensor;
    if (!r.motor.empty()) e["motor"] = r.motor;
    extra.push_back(std::move(e));
  }
  const bool draw =
      o.draw || (net.neurons.size() <= kMaxDrawnNeurons && net.links.size() <= kMaxDrawnLinks);
  MakeOutputDir(o.dir);
  for (const char* f : {"network.json", "network.dot"}) outs.Reserve(o.dir + "/" + f);
  if (draw) outs.Reserve(o.dir + "/network.svg");
  if (o.lesion) outs.Reserve(o.dir + "/lesions.csv");
  outs.Add(o.dir + "/network.json", NetworkJson(net, extra));
  const std::string graph = Dot(net, roles, o.robot);
  outs.Add(o.dir + "/network.dot", graph);
  if (draw) RunDot(graph, outs.Reserve(o.dir + "/network.svg"));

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
  if (draw) {
    std::printf("network in %s/ (network.json, network.dot, network.svg)\n", o.dir.c_str());
  } else {
    std::printf(
        "network in %s/ (network.json, network.dot; network.svg not drawn: more than %zu neurons "
        "or %zu links, which Graphviz takes minutes to lay out; --draw draws it)\n",
        o.dir.c_str(), kMaxDrawnNeurons, kMaxDrawnLinks);
  }
}

}  // namespace

void CheckAnalyzeCommandLine(const std::vector<std::string>& words) {
  ParseAnalyze(words, nullptr);
}

int AnalyzeCommand(const std::vector<std::string>& words) {
  Ranks& ranks = Ranks::Launched();
  const bool root = ranks.root();  // the one rank that prints and writes
  Args args({}, {});
  AnalyzeOptions o;
  EvolutionParams ep;
  Genome genome;
  Network net;
  std::vector<Role> roles;
  std::optional<robot::World> world;  // the lesion run's
  ranks.Agreed([&] {
    o = ParseAnalyze(words, &args);
    if (o.help) return;
    ep = ReplayParams(o.params_file, args);
    genome = ReadModule(o.genome, o.robot);
    net = ExtractNetwork(GrownEngine(ep.engine, ep, genome)->Dump(), genome, ep.dendrite);
    roles.assign(net.neurons.size(), Role());
    if (o.robot) roles = ControllerRoles(net);
    if (o.lesion) {
      CheckLesionMemory(net, ep);
      world.emplace(robot::ReadWorldFile(ep.worlds.front()));
    }
  });
  if (o.help) {
    if (root) std::cout << Help();
    return 0;
  }
  // Every output checked before the work (and the lesion run's memory bounded); all of them
  // appear at the end, or none.
  OutputSet outs;
  ranks.Agreed([&] {
    if (root) Describe(o, net, roles, &outs);
  });
  if (o.lesion) {
    const std::vector<Lesion> lesions = Lesions(ranks, net, genome, *world, ep);
    if (root) outs.Add(o.dir + "/lesions.csv", LesionTable(lesions, roles, ep));
  }
  if (root) outs.Commit();
  return 0;
}

}  // namespace codi
