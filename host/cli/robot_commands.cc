// codi sense and codi drive: the Khepera arena on its own, without a controller.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "common/files.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "robot/khepera.h"
#include "robot/svg.h"

namespace codi {

namespace {

const char kSenseHead[] =
    R"(usage: codi sense --world W --pose X Y HEADING_DEG [--noise on|off] [--seed N]

Prints the 8 IR proximity readings (0 nothing seen .. 1023 touching) of a Khepera at
the given pose in world W, on one line, sensor 0 first: 0 left 90, 1 left 45,
2 front left, 3 front right, 4 right 45, 5 right 90, 6 back right, 7 back left.

)";

const OptionTable& SenseOptionTable() {
  static const OptionTable table({
      Required(TextOption("world", "W", "world file (codi-world 1)")),
      Required(TextOption("pose", "X Y H",
                          "position in mm (x right, y up; each -1e6..1e6) and heading in "
                          "degrees, counter-clockwise from +x (-360..360)",
                          3)),
      ChoiceOption("noise", {"on", "off"}, "off",
                   "sensor noise: +-10 %, readings under 7 become 0..6"),
      SeedOption("seed", "1", "seed of the noise"),
  });
  return table;
}

const char kDriveHead[] =
    R"(usage: codi drive --world W --speeds L R [--steps N] [--noise on|off] [--seed N]
                  [--svg OUT.svg]

Drives a Khepera from the world's start pose with fixed motor values and prints,
after a '#' header, one line per step (step 0 is the start pose):
  step x y heading_deg s0 .. s7 fitness crashed
Each step travels (L+R)/4 mm and turns (R-L)/100 rad. fitness is the clockwise lap
fraction round the world's centre (0..1); crashed is 1 on the step whose move would
have made the body touch a wall; the robot stays where it was and the run stops.

)";

const OptionTable& DriveOptionTable() {
  static const OptionTable table({
      Required(TextOption("world", "W", "world file (codi-world 1)")),
      Required(IntegerOption("speeds", "L R", -10, 10, "", "left and right motor values", 2)),
      IntegerOption("steps", "N", 0, 10000000, "100", "steps to drive"),
      ChoiceOption("noise", {"on", "off"}, "off", "sensor and motor noise"),
      SeedOption("seed", "1", "seed of the noise"),
      TextOption("svg", "OUT.svg", "draw the world and the trajectory, written atomically"),
  });
  return table;
}

struct SenseOptions {
  bool help = false;
  std::string world;
  robot::Pose pose;
  bool noisy = false;
  std::uint64_t seed = 1;
};

SenseOptions ParseSense(const std::vector<std::string>& words) {
  const OptionTable& t = SenseOptionTable();
  const Args args = t.Parse(words);
  SenseOptions o;
  o.help = args.help();
  if (o.help) return o;
  const std::vector<std::string>& pose = args.all("pose");
  o.pose.p =
      robot::Vec2(args.real("pose", pose[0], -1e6, 1e6), args.real("pose", pose[1], -1e6, 1e6));
  o.pose.heading = args.real("pose", pose[2], -360, 360) * M_PI / 180;
  o.noisy = t.Choice(args, "noise") == "on";
  o.seed = t.Seed(args, "seed");
  o.world = t.Text(args, "world");
  return o;
}

struct DriveOptions {
  bool help = false;
  std::string world, svg;
  int left = 0, right = 0;
  long steps = 100;
  bool noisy = false;
  std::uint64_t seed = 1;
};

DriveOptions ParseDrive(const std::vector<std::string>& words) {
  const OptionTable& t = DriveOptionTable();
  const Args args = t.Parse(words);
  DriveOptions o;
  o.help = args.help();
  if (o.help) return o;
  o.left = static_cast<int>(t.Integer(args, "speeds", 0));
  o.right = static_cast<int>(t.Integer(args, "speeds", 1));
  o.steps = t.Integer(args, "steps");
  o.noisy = t.Choice(args, "noise") == "on";
  o.seed = t.Seed(args, "seed");
  o.world = t.Text(args, "world");
  o.svg = t.Text(args, "svg");
  return o;
}

}  // namespace

void CheckSenseCommandLine(const std::vector<std::string>& words) { ParseSense(words); }
void CheckDriveCommandLine(const std::vector<std::string>& words) { ParseDrive(words); }

int SenseCommand(const std::vector<std::string>& words) {
  const SenseOptions o = ParseSense(words);
  if (o.help) {
    std::cout << kSenseHead << SenseOptionTable().Help();
    return 0;
  }
  const robot::Pose pose = o.pose;
  const bool noisy = o.noisy;
  SplitMix64 rng(o.seed);
  const robot::World world = robot::ReadWorldFile(o.world);
  if (world.Clearance(pose.p) <= robot::kBodyRadius) {
    throw std::runtime_error("--pose: the robot would be inside or against a wall or box");
  }
  std::string line;
  for (int i = 0; i < robot::kSensorCount; ++i) {
    line +=
        (i ? " " : "") + std::to_string(robot::ReadSensor(world, pose, i, noisy ? &rng : nullptr));
  }
  std::cout << line << "\n";
  return 0;
}

int DriveCommand(const std::vector<std::string>& words) {
  const DriveOptions o = ParseDrive(words);
  if (o.help) {
    std::cout << kDriveHead << DriveOptionTable().Help();
    return 0;
  }
  const int left = o.left, right = o.right;
  const long steps = o.steps;
  SplitMix64 rng(o.seed);
  SplitMix64* noise = o.noisy ? &rng : nullptr;
  const robot::World world = robot::ReadWorldFile(o.world);
  // The picture's file checked before any step is printed.
  OutputSet outs;
  if (!o.svg.empty()) outs.Reserve(o.svg);

  robot::Pose pose = world.start();
  robot::LapFitness fitness(world.centre(), pose.p);
  std::vector<robot::Pose> path{pose};
  std::string out = "# step x y heading_deg s0 s1 s2 s3 s4 s5 s6 s7 fitness crashed\n";
  bool crashed = false;
  for (long step = 0;; ++step) {
    char buf[160];
    int n = std::snprintf(buf, sizeof buf, "%ld %.3f %.3f %.3f", step, pose.p.x(), pose.p.y(),
                          robot::HeadingDegrees(pose.heading));
    out.append(buf, static_cast<std::size_t>(n));
    for (int i = 0; i < robot::kSensorCount; ++i) {
      out += " " + std::to_string(robot::ReadSensor(world, pose, i, noise));
    }
    n = std::snprintf(buf, sizeof buf, " %.6f %d\n", fitness.fitness(), crashed ? 1 : 0);
    out.append(buf, static_cast<std::size_t>(n));
    if (crashed || step == steps) break;
    crashed = robot::Move(world, &pose, left, right, noise);
    if (!crashed) {
      fitness.Update(pose.p);
      path.push_back(pose);
    }
    if (out.size() > (1 << 20)) {
      std::cout << out;
      out.clear();
    }
  }
  std::cout << out;
  if (!o.svg.empty()) outs.Add(o.svg, robot::TrajectorySvg(world, path, crashed));
  outs.Commit();
  return 0;
}

}  // namespace codi
