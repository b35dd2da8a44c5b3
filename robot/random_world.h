// random_world.h: seeded random arenas, closed corridor loops for training and testing
// controllers on worlds they were not bred in; and the check that a world has such a loop.
//
// An arena is built round a centre line C, a simple polygon: a rectangle, a convex polygon of 5
// to 8 sides, an L (a rectangle without one corner) or a notched rectangle (one side pushed in
// to a V), the last two non-convex. The walls are C offset outwards and inwards by half the
// corridor width (mitred corners), so the corridor is that wide along every straight part; the
// whole arena is turned by a random angle. The start is the middle of C's first side, heading
// clockwise round the centre, which is a point of the island (the inner wall's inside).
#ifndef CODI_ROBOT_RANDOM_WORLD_H_
#define CODI_ROBOT_RANDOM_WORLD_H_

#include <cstdint>
#include <string>
#include <vector>

#include "robot/world.h"

namespace codi::robot {

enum class ArenaShape { kAny, kRect, kPolygon, kLShape, kNotch };
// "any", "rect", "polygon", "lshape", "notch".
const char* ArenaShapeName(ArenaShape shape);
const std::vector<std::string>& ArenaShapeNames();

struct RandomWorldOptions {
  double width_lo = 180, width_hi = 300;  // corridor width, mm
  double size_lo = 800, size_hi = 1500;   // each side of the loop's outer bounding box, mm
  ArenaShape shape = ArenaShape::kAny;    // kAny: one of the four, drawn from the seed
};

// The bounds of the options: widths 80..1000 mm, sizes 300..10000 mm, and the smallest size at
// least 2.5 times the widest corridor (so that an island remains).
void CheckRandomWorldOptions(const RandomWorldOptions& o);

struct RandomArena {
  std::string text;  // the codi-world 1 file
  ArenaShape shape = ArenaShape::kRect;
  double width = 0;               // the corridor width drawn
  std::vector<Vec2> centre_line;  // C, counter-clockwise, in the world's coordinates
};

// The arena of one seed; the same seed and options give the same text on every machine.
RandomArena RandomWorld(std::uint64_t seed, const RandomWorldOptions& options);

// Whether a robot body (kBodyRadius) can drive from the world's start round its centre and back:
// the free space reachable from the start, on a grid of at most 5 mm, holds a closed path that
// winds once round the centre, and the centre is not in that space (it is inside an island the
// robot drives round, so the start is away from it and the lap angle is defined).
bool HasLoop(const World& world);

}  // namespace codi::robot

#endif  // CODI_ROBOT_RANDOM_WORLD_H_
