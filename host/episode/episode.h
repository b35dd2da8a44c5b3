// episode.h: one episode of spec section 8, one robot driven by one machine lane: its pose,
// world, noise stream, lap fitness and end. The batch (RunEpisodes, controller.cc) senses every
// lane's robot, injects, steps the engine, reads the outputs and moves each robot through its
// Episode.
#ifndef CODI_HOST_EPISODE_H_
#define CODI_HOST_EPISODE_H_

#include <vector>

#include "host/io/controller_io.h"
#include "host/io/episode_robot.h"
#include "robot/khepera.h"
#include "sim/engine.h"

namespace codi {

class Episode {
 public:
  // The episode of machine lane `lane` from `start`, in start.world or else `world`; early_end:
  // the exact early end (controller.h) is on for it.
  Episode(const LaneStart& start, const robot::World& world, const EpisodeParams& params,
          bool early_end, int lane);

  // Reads the controller's four sensors (kInputSensors order), scaled by ScaleSensor.
  void Sense(int scaled[4]);
  // One sample's move by the output neurons' words: true when the episode ends there (its
  // result then set, *early set when it ended by the exact early end). engine: the lane's
  // machine, whose state the early end compares; track, when not null, gets the pose before
  // the move and the wheel speeds.
  bool Move(CellWord left, CellWord right, const Engine& engine, std::vector<TrackPoint>* track,
            bool* early);

  const EpisodeResult& result() const { return robot_.result(); }
  const robot::Pose& pose() const { return robot_.pose(); }

 private:
  // The exact early end's check after a sample in which the robot stands (or not): true when
  // the lane repeats a state it had while standing, so its result is known (then set).
  bool Repeats(bool stands, const Engine& engine);

  const EpisodeParams* params_;
  EpisodeRobot robot_;
  int lane_;
  bool early_end_;
  // The early end: samples the robot has stood still, the sample of the next check, the state
  // kept for it and the samples left to compare with it.
  int still_ = 0, check_at_ = 2, compare_left_ = 0;
  std::vector<CellWord> kept_;
};

}  // namespace codi

#endif  // CODI_HOST_EPISODE_H_
