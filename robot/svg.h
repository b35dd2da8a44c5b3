// svg.h: pictures as SVG text: the world with a trajectory (the seed paper's Fig. 7) and
// simple line plots of values over time (its Figs. 5 and 6).
#ifndef CODI_ROBOT_SVG_H_
#define CODI_ROBOT_SVG_H_

#include <string>
#include <vector>

#include "robot/world.h"

namespace codi::robot {

// The walls and boxes, the fitness centre, the start pose, the path through the given poses
// and, when crashed, a cross where the robot stopped.
std::string TrajectorySvg(const World& world, const std::vector<Pose>& path, bool crashed);

// The world, the path so far, and the robot at pose with its 8 IR sensors' rays (each 60 mm,
// drawn the thicker the higher its reading) and readings, under a title: one moment of an
// episode (the seed paper's Fig. 4).
std::string SnapshotSvg(const World& world, const std::vector<Pose>& path, const Pose& pose,
                        const int readings[8], const std::string& title);

struct Series {
  std::string name;
  std::vector<double> values;  // one per step
};

// Each series as a line over the step axis, stacked in its own band when stacked is true
// (activations of many neurons), else all in one frame with a legend (wheel speeds). Each
// value stands for steps_per_value steps (a series kept every k-th step).
std::string LinePlotSvg(const std::string& title, const std::vector<Series>& series, bool stacked,
                        long steps_per_value = 1);

}  // namespace codi::robot

#endif  // CODI_ROBOT_SVG_H_
