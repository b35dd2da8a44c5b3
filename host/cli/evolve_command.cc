// codi evolve: the seed paper's experiment, resumable.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/files.h"
#include "common/input_error.h"
#include "common/printf.h"
#include "common/progress.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "host/mpi/ranks.h"
#include "robot/plot.h"

namespace codi {

namespace {

const char kEvolveUsage[] =
    R"(usage: codi evolve [--world W ... | --worlds DIR] [--population P] [--generations G] [--seed S]
                   [--settle K] [--max-samples N] [--trials N]
                   [--engine packed|reference|verilator] [--out DIR] [--resume DIR]
                   [more options below]

Evolves 5x5x5 CoDi-1Bit controllers that drive the Khepera clockwise round world W
(spec section 8): each genome is grown, Khepera sensors 0, 2, 3, 5 are injected on
the module's side faces, the wheels follow the top and bottom face-centre neurons,
and fitness is the clockwise lap fraction reached before a crash (1.0 = a full lap),
the mean over the trials. With several worlds (--world repeated, --worlds DIR or
--random-worlds N) every genome meets each of them, and the fitness is the mean (or
with --aggregate min the minimum) of its per-world fitness values; log.csv shows the
generation best's fitness on every world. With --validation-worlds N the elite is
also run, every generation, on a validation set (the world files and N random arenas
never trained on, new start poses and noise); best.genome is then the genome of the
best validation fitness, and the run stops when one laps every validation episode.
Each generation is evaluated as one batch,
one engine lane per genome, world and trial. Every random number comes from the seed, so a run is
reproduced exactly, on any engine; trial t's start pose and noise depend only on
the seed and t. DIR holds params.txt, a checkpoint from the start, and after every
generation log.csv, log.json, fitness.svg (best, mean and spread per generation) and
best.genome (the best so far, I/O neurons forced), each written atomically; --resume
DIR continues a stopped or killed run with the same results. The checkpoint records the
run's parameters and a digest of each world file: a resume whose params.txt or worlds
differ is refused, naming what differs. One codi at a time works in DIR (DIR/codi.lock).
Under mpirun (or srun) each generation's lanes are spread over the ranks, with the same
results (docs/scaling.md); --threads is then per rank.

)";

const OptionTable& EvolveOptionTable() {
  static const OptionTable table(
      ParamTableOptions(false) +
      std::vector<Option>{
          TextOption("worlds", "DIR", "every *.world file in DIR (instead of --world)"),
          TextOption("out", "DIR", "where the results go (default out/evolve)"),
          TextOption("resume", "DIR",
                     "continue the run in DIR; its options come from DIR/params.txt, and only "
                     "--generations may change (raise) the total"),
      });
  return table;
}

std::string EvolveHelp() { return kEvolveUsage + EvolveOptionTable().Help(); }

// A world's name as a column: letters, digits, '-' and '_' kept, anything else '_'.
std::string Column(const std::string& name) {
  std::string out = "best_on_";
  for (char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

std::string Csv(const std::vector<GenerationLog>& log, const std::vector<std::string>& worlds,
                bool validation) {
  std::string s = "generation,best,mean,spread,best_so_far,elapsed_s,evaluations_per_s";
  if (worlds.size() > 1) {
    for (const std::string& w : worlds) s += "," + Column(w);
  }
  if (validation) s += ",validation,best_validation";
  s += "\n";
  for (const GenerationLog& e : log) {
    s += Printf("%d,%.6f,%.6f,%.6f,%.6f,%.3f,%.1f", e.generation, e.best, e.mean, e.spread,
                e.best_so_far, e.elapsed, e.evaluations_per_second);
    for (double w : e.worlds) s += Printf(",%.6f", w);
    if (validation) s += Printf(",%.6f,%.6f", e.validation, e.best_validation);
    s += "\n";
  }
  return s;
}

// log.json: one object per generation, its numbers rounded as log.csv's.
std::string Json(const std::vector<GenerationLog>& log, const std::vector<std::string>& worlds,
                 bool validation) {
  auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const GenerationLog& e : log) {
    nlohmann::ordered_json g;
    g["generation"] = e.generation;
    g["best"] = rounded(e.best, 1e6);
    g["mean"] = rounded(e.mean, 1e6);
    g["spread"] = rounded(e.spread, 1e6);
    g["best_so_far"] = rounded(e.best_so_far, 1e6);
    g["elapsed_s"] = rounded(e.elapsed, 1e3);
    g["evaluations_per_s"] = rounded(e.evaluations_per_second, 1e1);
    for (std::size_t w = 0; w < e.worlds.size() && w < worlds.size(); ++w) {
      g[Column(worlds[w])] = rounded(e.worlds[w], 1e6);
    }
    if (validation) {
      g["validation"] = rounded(e.validation, 1e6);
      g["best_validation"] = rounded(e.best_validation, 1e6);
    }
    out.push_back(std::move(g));
  }
  return out.dump(1) + "\n";
}

// Best, mean and mean +- spread of the fitness per generation.
std::string FitnessSvg(const std::vector<GenerationLog>& log) {
  robot::PlotPanel panel{"fitness", {}, 0, 1, 300};
  robot::PlotSeries best{"best", {}, {}}, mean{"mean", {}, {}}, hi{"mean + spread", {}, {}},
      lo{"mean - spread", {}, {}};
  for (const GenerationLog& e : log) {
    const double g = e.generation;
    for (robot::PlotSeries* se : {&best, &mean, &hi, &lo}) se->x.push_back(g);
    best.y.push_back(e.best);
    mean.y.push_back(e.mean);
    hi.y.push_back(std::min(1.0, e.mean + e.spread));
    lo.y.push_back(std::max(0.0, e.mean - e.spread));
  }
  panel.series = {best, mean, hi, lo};
  return robot::PanelsSvg("fitness per generation (1.0: a full lap)", "generation", {panel}, {});
}

std::string Clock(double seconds) {
  const long s = std::lround(std::min(seconds, kMaxElapsed));
  return Printf("%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
}

void ShowGeneration(const Evolution& ev, bool tty) {
  const GenerationLog& e = ev.log().back();
  const int total = ev.params().generations;
  const double per_gen = e.elapsed / static_cast<double>(ev.log().size());
  const int done = e.generation + 1;
  const int width = 24;
  const int filled = width * std::min(done, total) / total;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  const std::string validation =
      e.best_validation >= 0 ? Printf("  validation %.3f", e.best_validation) : "";
  const std::string line =
      Printf("[%s] gen %d/%d  best %.3f  mean %.3f%s  %.0f evals/s  left %s", bar.c_str(), done,
             total, e.best_so_far, e.mean, validation.c_str(), e.evaluations_per_second,
             Clock(per_gen * std::max(0, total - done)).c_str());
  if (tty) {
    std::cerr << "\r" << line << "\x1b[K" << std::flush;
  } else {
    std::cerr << line << "\n";
  }
}

struct EvolveOptions {
  bool help = false;
  bool resume = false;
  std::string dir;
  EvolutionParams params;  // from the flags; on --resume, from DIR/params.txt when run
};

// The command line alone, without reading any file.
EvolveOptions ParseEvolve(const std::vector<std::string>& words, Args* args_out) {
  const Args args = EvolveOptionTable().Parse(words);
  EvolveOptions o;
  o.help = args.help();
  if (o.help) return o;
  o.resume = args.has("resume");
  o.dir = o.resume ? args.get("resume", "") : args.get("out", "out/evolve");
  if (o.resume) {
    for (const Option& f : EvolveOptionTable().options()) {
      if (f.name != "resume" && f.name != "generations" && args.has(f.name)) {
        throw UsageError("--" + f.name +
                         " cannot be combined with --resume (the run's options are in its "
                         "params.txt)");
      }
    }
  }
  ApplyParamFlags(args, false, &o.params);
  const std::vector<std::string> worlds = WorldFlags(args, true);
  if (!worlds.empty()) o.params.worlds = worlds;
  if (!o.resume) CheckCommandLineParams(o.params);
  if (args_out) *args_out = args;
  return o;
}

// The line codi evolve starts with: the engine, the batch, the worlds; resumed_at >= 0: the
// generation a resumed run goes on from; stale: unfinished files removed.
std::string StartLine(const EvolutionParams& p, int resumed_at, int stale, int ranks) {
  std::string worlds = WorldCount(p) == 1
                           ? "world " + p.worlds[0]
                           : std::to_string(WorldCount(p)) + " worlds (" +
                                 (p.aggregate == Aggregate::kMin ? "min" : "mean") + ")";
  if (p.validation_worlds > 0) {
    worlds += ", validation on " + std::to_string(ValidationWorldCount(p)) + " worlds";
  }
  return "codi evolve: " + p.engine + " engine" +
         (ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : "") +
         (p.islands > 1 ? ", " + std::to_string(p.islands) + " islands" : "") + ", population " +
         std::to_string(p.population) + " x " + std::to_string(p.trials) + " trial(s), settle " +
         std::to_string(p.episode.settle) + ", " + worlds +
         (resumed_at >= 0 ? ", resumed at generation " + std::to_string(resumed_at) : "") +
         (stale ? ", removed " + std::to_string(stale) + " unfinished file(s)" : "") + "\n";
}

// A generation's files: the logs, the best genome, the plot and the checkpoint, each atomically.
void WriteGeneration(const Evolution& ev, const EvolutionParams& p, const std::string& dir) {
  const bool validation = p.validation_worlds > 0;
  WriteFileAtomic(dir + "/log.csv", Csv(ev.log(), ev.world_names(), validation));
  WriteFileAtomic(dir + "/log.json", Json(ev.log(), ev.world_names(), validation));
  WriteFileAtomic(dir + "/best.genome", FormatGenome(ev.best()));
  WriteFileAtomic(dir + "/fitness.svg", FitnessSvg(ev.log()));
  WriteFileAtomic(dir + "/checkpoint", ev.Checkpoint());
}

// Throws unless the run has done no more generations than p asks for.
void CheckGenerations(const Evolution& ev, const EvolutionParams& p, const Args& args,
                      const std::string& dir) {
  if (ev.generation() <= p.generations) return;
  const std::string done = std::to_string(ev.generation());
  if (args.has("generations")) {
    throw UsageError("--generations " + std::to_string(p.generations) + ": the run in " +
                     ShownPath(dir) + " has done " + done + " generations; give " + done +
                     " or more");
  }
  throw InputError(ShownPath(dir) + "/params.txt: generations " + std::to_string(p.generations) +
                   " is fewer than the " + done + " the checkpoint has done");
}

// A run set up on every rank, each part agreed (Ranks::Agreed): its parameters (from params.txt
// on --resume), the GA restored or started, the files checked, then on rank 0 the unfinished
// files removed and params.txt and the first checkpoint written.
struct ReadyRun {
  EvolutionParams params;
  std::unique_ptr<Evolution> run;
  int stale = 0;  // unfinished files removed
};

ReadyRun SetUpRun(Ranks& ranks, const EvolveOptions& o, const Args& args,
                  std::unique_ptr<DirLock>* lock) {
  const bool root = ranks.root(), resume = o.resume;
  const std::string& dir = o.dir;
  const std::string checkpoint = dir + "/checkpoint";
  ReadyRun ready;
  EvolutionParams& p = ready.params;
  p = o.params;
  bool restored = false;
  ranks.Agreed([&] {
    if (resume) {
      p = ParseParams(ReadTextFile(dir + "/params.txt"), dir + "/params.txt");
      ApplyParamFlags(args, false, &p);  // --generations
    } else {
      for (std::string& w : p.worlds) w = std::filesystem::absolute(w).lexically_normal().string();
    }
    if (root) CheckNoRunIn(dir, resume);
    CheckCommandLineParams(p);
    // Reads the worlds: a bad file fails here, before anything is written.
    ready.run = std::make_unique<Evolution>(p, ranks);
    if (!resume && root) {
      MakeOutputDir(dir);
      if (!*lock) *lock = std::make_unique<DirLock>(dir);
      CheckNoRunIn(dir, resume);  // again, now that no other codi can start a run here
    }
    restored = resume && std::filesystem::exists(checkpoint);
    if (restored) {
      ready.run->Restore(ReadTextFile(checkpoint), checkpoint);
    } else {
      ready.run->Start();
    }
    CheckGenerations(*ready.run, p, args, dir);
    // Every file the run writes, checked before its first generation.
    if (root) {
      for (const char* f :
           {"params.txt", "checkpoint", "log.csv", "log.json", "best.genome", "fitness.svg"}) {
        CheckOutputFile(dir + "/" + f);
      }
    }
  });
  ranks.Agreed([&] {
    if (!root) return;
    ready.stale = RemoveStaleTemps(dir);
    if (!resume || args.has("generations")) WriteFileAtomic(dir + "/params.txt", FormatParams(p));
    // A checkpoint before the first generation, so that a run killed at any moment resumes.
    if (!restored) WriteFileAtomic(checkpoint, ready.run->Checkpoint());
  });
  return ready;
}

}  // namespace

void CheckEvolveCommandLine(const std::vector<std::string>& words) { ParseEvolve(words, nullptr); }

int EvolveCommand(const std::vector<std::string>& words) {
  Ranks& ranks = Ranks::Launched();
  const bool root = ranks.root();  // the one rank that prints and writes
  Args args({}, {});
  EvolveOptions o;
  std::unique_ptr<DirLock> lock;
  // One process at a time in a run's folder: the lock is taken before anything in it is read.
  ranks.Agreed([&] {
    o = ParseEvolve(words, &args);
    if (!o.help && root) lock = LockRunFolder(o.dir, o.resume);
  });
  if (o.help) {
    if (root) std::cout << EvolveHelp();
    return 0;
  }
  const bool resume = o.resume;
  const std::string dir = o.dir;
  ReadyRun ready = SetUpRun(ranks, o, args, &lock);
  const EvolutionParams& p = ready.params;
  Evolution& ev = *ready.run;
  const bool tty = ::isatty(2) != 0;
  if (root) std::cerr << StartLine(p, resume ? ev.generation() : -1, ready.stale, ranks.size());
  // A generation that takes long (a large batch) shows how many of its episodes have ended.
  std::unique_ptr<Progress> episodes;
  ev.SetEpisodeProgress([&](long ended) {
    if (episodes) episodes->Update(ended);
  });
  long batches = 0;  // generations run by this session
  while (!ev.Done()) {
    ++batches;
    if (root) {
      episodes = std::make_unique<Progress>(
          "codi evolve: generation " + std::to_string(ev.generation() + 1), GenerationLaneCount(p),
          "episodes");
    }
    ev.Step();
    if (!root) continue;
    episodes->Done();
    WriteGeneration(ev, p, dir);
    ShowGeneration(ev, tty);
  }
  if (!root) return 0;
  if (tty) std::cerr << "\n";
  if (ranks.size() > 1) std::cerr << ranks.TrafficLine("codi evolve", batches);
  if (ev.log().empty()) {
    std::printf("no generation left to run (%d of %d done); results in %s/\n", ev.generation(),
                p.generations, dir.c_str());
    return 0;
  }
  const GenerationLog& last = ev.log().back();
  const std::string validation =
      p.validation_worlds > 0 ? Printf(", best validation %.4f", ev.best_validation()) : "";
  std::printf("best fitness %.4f%s after %d generations (%.1f s); results in %s/\n",
              ev.best_fitness(), validation.c_str(), last.generation + 1, last.elapsed,
              dir.c_str());
  return 0;
}

}  // namespace codi
