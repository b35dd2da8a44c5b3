// world.h: the 2-D arena the Khepera drives in: walls as line segments, solid boxes, the start
// pose and the centre O for fitness, read from a codi-world file. Coordinates are mm, x to the
// right and y up; headings are radians counter-clockwise from +x.
#ifndef CODI_ROBOT_WORLD_H_
#define CODI_ROBOT_WORLD_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "robot/body.h"

namespace codi::robot {

using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 a, b;
};

struct Box {
  double x, y, w, h;  // lower-left corner and size
  bool Contains(const Vec2& p) const {
    return p.x() > x && p.x() < x + w && p.y() > y && p.y() < y + h;
  }
};

struct Pose {
  Vec2 p = Vec2::Zero();
  double heading = 0;  // radians, counter-clockwise from +x
};

// A malformed world file: "FILE:LINE: what was expected".
using WorldError = InputError;

// The bounds of a world file: each side kMinSide..kMaxSide mm, at most kMaxWalls walls and
// boxes together (so building a world's wall index takes bounded time and memory).
inline constexpr double kMinSide = 100;
inline constexpr double kMaxSide = 20000;
inline constexpr int kMaxWalls = 4096;

// A world is built whole, then only read: its wall index is made once, in the constructor.
class World {
 public:
  World(double width, double height, std::vector<Segment> walls, std::vector<Box> boxes,
        const Pose& start, const Vec2& centre);

  double width() const { return width_; }
  double height() const { return height_; }
  const Pose& start() const { return start_; }
  const Vec2& centre() const { return centre_; }
  const std::vector<Segment>& walls() const { return walls_; }  // as given, without border
  const std::vector<Box>& boxes() const { return boxes_; }
  // Every wall segment: the border, the walls, the boxes' edges.
  const std::vector<Segment>& segments() const { return segments_; }

  // Indices into segments() of every segment that can lie within kReach of a point in p's
  // grid cell (p inside the world).
  const std::vector<int>& Near(const Vec2& p) const;
  // The same for kBodyRadius: every segment the body can touch with its centre in p's cell.
  const std::vector<int>& NearBody(const Vec2& p) const;
  // Distance from p to the nearest wall; negative inside a box or outside the world.
  double Clearance(const Vec2& p) const;
  // The nearest hits of three rays from one point: t[k] for the ray o + t*u[k] (u[k] unit),
  // 0 <= t[k] <= max_t[k], or a value > max_t[k] when the ray meets no wall that near.
  void Cast3(const Vec2& o, const Vec2 u[3], const double max_t[3], double t[3]) const;
  // Rays k < n from (ox[k], oy[k]) along the unit (ux[k], uy[k]), cast over the walls near p
  // (Near(p)): t[k] comes in as a bound and leaves as the nearest hit's t below it, when there
  // is one. Every wall a ray meets within its bound is counted when the ray lies within kReach
  // of p that far; each ray's arithmetic is Cast3's.
  void CastRays(const Vec2& p, int n, const double* ox, const double* oy, const double* ux,
                const double* uy, double* t) const;

 private:
  void AddSegment(const Vec2& a, const Vec2& b);
  int CellOf(const Vec2& p) const;  // p's grid cell, -1 outside the grid
  // One ray of CastRays.
  void Cast1(const std::vector<int>& near, double ox, double oy, double ux, double uy,
             double* t) const;

  double width_, height_;
  Pose start_;
  Vec2 centre_;
  std::vector<Segment> walls_;
  std::vector<Box> boxes_;
  std::vector<Segment> segments_;
  // Uniform grid of kCell-mm cells over the world; per cell, the segments within kReach of it
  // and those within kBodyRadius.
  static constexpr double kCell = 25.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> near_, near_body_;
  std::vector<int> all_;
};

// Distance from p to the segment s, and its square (the distance is its correctly rounded
// square root, so d <= r exactly when the square is <= r * r for an r whose square is exact).
double SegmentDistance(const Vec2& p, const Segment& s);
double SegmentDistanceSquared(const Vec2& p, const Segment& s);

// Parses a codi-world 1 file (see README); name is used in error messages.
World ParseWorld(const std::string& text, const std::string& name);
World ReadWorldFile(const std::string& path);

}  // namespace codi::robot

#endif  // CODI_ROBOT_WORLD_H_
