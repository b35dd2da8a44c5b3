// robot-bench: Khepera arena steps per second (read sensors, choose wheel speeds, move,
// collide, update the lap fitness) in the default world, with the four sensors the controller
// uses (0, 2, 3, 5) and with all eight, with and without noise. items_per_second is robot
// steps per second.
#include <benchmark/benchmark.h>

#include <string>

#include "robot/khepera.h"

namespace codi::robot {
namespace {

void BM_RobotStep(benchmark::State& state) {
  const World world = ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/default.world");
  const bool eight = state.range(0) == 8;
  const bool noisy = state.range(1) != 0;
  const int four[] = {0, 2, 3, 5};
  const int all[] = {0, 1, 2, 3, 4, 5, 6, 7};
  SplitMix64 rng(1);
  SplitMix64* noise = noisy ? &rng : nullptr;
  Pose pose = world.start();
  LapFitness fitness(world.centre(), pose.p);
  int s[kSensorCount] = {};
  for (auto _ : state) {
    int v[kSensorCount];
    if (eight) {
      ReadSensors(world, pose, all, 8, s, noise);
    } else {
      ReadSensors(world, pose, four, 4, v, noise);
      for (int i = 0; i < 4; ++i) s[four[i]] = v[i];
    }
    // A reactive driver that keeps moving round the loop: turn away from what is near.
    const int front = s[2] + s[3];
    const int left = 5;
    const int right = front > 300 ? -5 : (s[5] > 300 ? 0 : 5);
    if (Move(world, &pose, left, right, noise)) {
      pose = world.start();
      fitness = LapFitness(world.centre(), pose.p);
    } else {
      fitness.Update(pose.p);
    }
    benchmark::DoNotOptimize(fitness);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_RobotStep)
    ->ArgNames({"sensors", "noise"})
    ->Args({4, 0})
    ->Args({8, 0})
    ->Args({4, 1})
    ->Args({8, 1});

}  // namespace
}  // namespace codi::robot

BENCHMARK_MAIN();
