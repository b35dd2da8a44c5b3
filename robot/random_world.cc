#include "robot/random_world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "common/printf.h"
#include "common/random.h"

namespace codi::robot {

namespace {

using Polygon = std::vector<Vec2>;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double SignedArea(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += Cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// A counter-clockwise polygon whose edges meet only at their shared corners.
bool Simple(const Polygon& p) {
  const std::size_t n = p.size();
  if (n < 3 || SignedArea(p) <= 0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (SegmentsCross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

// p's edges moved outwards (d > 0) or inwards (d < 0) by |d|, corners mitred; empty when an
// edge would turn round (the offset is too large for the polygon).
Polygon Offset(const Polygon& p, double d) {
  const std::size_t n = p.size();
  std::vector<Vec2> dir(n), normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    dir[i] = (p[(i + 1) % n] - p[i]).normalized();
    normal[i] = Vec2(dir[i].y(), -dir[i].x());  // outwards for a counter-clockwise polygon
  }
  Polygon out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t h = (i + n - 1) % n;
    // The lines of edges h and i, each moved by d, meet at out[i].
    const Vec2 a = p[i] + d * normal[h], b = p[i] + d * normal[i];
    const double den = Cross(dir[h], dir[i]);
    if (std::abs(den) < 1e-9) return {};
    const double t = Cross(b - a, dir[i]) / den;
    out[i] = a + t * dir[h];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if ((out[(i + 1) % n] - out[i]).dot(dir[i]) <= 1) return {};
  }
  return Simple(out) ? out : Polygon{};
}

double Uniform(SplitMix64& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

struct Outline {
  Polygon centre_line;  // counter-clockwise, first side the start's
  Vec2 centre;          // a point of the island
};

// The four shapes, each with sides a x b (the centre line's bounding box) and corridor width w.
Outline Rect(double a, double b) { return {{{0, 0}, {a, 0}, {a, b}, {0, b}}, {a / 2, b / 2}}; }

Outline ConvexPolygon(SplitMix64& rng, double a, double b) {
  const int k = 5 + static_cast<int>(rng.below(4));
  for (;;) {
    Polygon p;
    // Corners on an ellipse, evenly spaced and jittered, the first side at the bottom.
    const double step = 2 * M_PI / k;
    for (int i = 0; i < k; ++i) {
      const double angle = -M_PI / 2 - step / 2 + i * step + Uniform(rng, -0.2, 0.2) * step;
      p.emplace_back(a / 2 * std::cos(angle), b / 2 * std::sin(angle));
    }
    bool convex = Simple(p);
    for (int i = 0; convex && i < k; ++i) {
      const Vec2& u = p[static_cast<std::size_t>(i)];
      const Vec2& v = p[static_cast<std::size_t>((i + 1) % k)];
      const Vec2& x = p[static_cast<std::size_t>((i + 2) % k)];
      convex = Cross(v - u, x - v) > 0;
    }
    if (convex) return {p, Vec2::Zero()};
  }
}

Outline LShape(SplitMix64& rng, double a, double b, double w) {
  // The top right corner cut away, leaving arms at least w + 120 wide.
  const double arm = w + 120;
  const double ca = Uniform(rng, 0.25, 0.55) * a, cb = Uniform(rng, 0.25, 0.55) * b;
  const double cut_a = std::min(ca, a - arm), cut_b = std::min(cb, b - arm);
  if (cut_a < 60 || cut_b < 60) return Rect(a, b);  // too small for an L
  return {{{0, 0}, {a, 0}, {a, b - cut_b}, {a - cut_a, b - cut_b}, {a - cut_a, b}, {0, b}},
          {(a - cut_a) / 2, (b - cut_b) / 2}};
}

Outline Notch(SplitMix64& rng, double a, double b, double w) {
  // The top side pushed down to a V whose tip leaves the island at least 120 mm high.
  const double depth = std::min(Uniform(rng, 0.15, 0.35) * b, b - w - 120);
  const double tip = Uniform(rng, 0.35, 0.65) * a;
  if (depth < 40) return Rect(a, b);  // too small for a notch
  return {{{0, 0}, {a, 0}, {a, b}, {tip, b - depth}, {0, b}}, {tip, (b - depth) / 2}};
}

}  // namespace

const std::vector<std::string>& ArenaShapeNames() {
  static const std::vector<std::string> kNames = {"any", "rect", "polygon", "lshape", "notch"};
  return kNames;
}

const char* ArenaShapeName(ArenaShape shape) {
  return ArenaShapeNames()[static_cast<std::size_t>(shape)].c_str();
}

void CheckRandomWorldOptions(const RandomWorldOptions& o) {
  auto range = [](const char* what, double lo, double hi, double min, double max) {
    if (!(lo >= min && hi <= max && lo <= hi)) {
      throw std::invalid_argument(Printf("%s range %g:%g: expected LO:HI with %g <= LO <= HI <= %g",
                                         what, lo, hi, min, max));
    }
  };
  range("width", o.width_lo, o.width_hi, 80, 1000);
  range("size", o.size_lo, o.size_hi, 300, 10000);
  if (o.size_lo < 2.5 * o.width_hi) {
    throw std::invalid_argument(Printf(
        "size range %g:%g: the smallest size must be at least 2.5 x the widest corridor (%g)",
        o.size_lo, o.size_hi, 2.5 * o.width_hi));
  }
}

RandomArena RandomWorld(std::uint64_t seed, const RandomWorldOptions& options) {
  CheckRandomWorldOptions(options);
  SplitMix64 rng(seed);
  RandomArena arena;
  arena.shape = options.shape;
  if (arena.shape == ArenaShape::kAny) arena.shape = static_cast<ArenaShape>(1 + rng.below(4));
  const double w = Uniform(rng, options.width_lo, options.width_hi);
  arena.width = w;
  // The outer wall's bounding box is the size drawn; the centre line's is w smaller.
  const double a = Uniform(rng, options.size_lo, options.size_hi) - w;
  const double b = Uniform(rng, options.size_lo, options.size_hi) - w;
  // An outline whose walls cannot be offset by half the width (a polygon side or a notch
  // shorter than the corridor is wide) is drawn again, from the same stream.
  Outline outline;
  double turn = 0;
  Polygon outer, inner;
  for (int attempt = 0; outer.empty() || inner.empty(); ++attempt) {
    if (attempt == 1000) throw std::logic_error("random world: no outline could be offset");
    switch (arena.shape) {
      case ArenaShape::kPolygon:
        // An ellipse's inscribed polygon is smaller than its box: scaled up to reach it.
        outline = ConvexPolygon(rng, a * 1.1, b * 1.1);
        break;
      case ArenaShape::kLShape:
        outline = LShape(rng, a, b, w);
        break;
      case ArenaShape::kNotch:
        outline = Notch(rng, a, b, w);
        break;
      default:
        outline = Rect(a, b);
        break;
    }
    turn = Uniform(rng, 0, 2 * M_PI);
    outer = Offset(outline.centre_line, w / 2);
    inner = Offset(outline.centre_line, -w / 2);
  }
  // Turned, then moved so that the outer wall keeps a margin to the world's border.
  const Eigen::Rotation2Dd rot(turn);
  auto turned = [&](Polygon p) {
    for (Vec2& v : p) v = rot * v;
    return p;
  };
  outer = turned(outer);
  inner = turned(inner);
  Polygon line = turned(outline.centre_line);
  Vec2 centre = rot * outline.centre;
  Vec2 lo = outer[0], hi = outer[0];
  for (const Vec2& v : outer) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double margin = 20;
  const Vec2 shift = Vec2(margin, margin) - lo;
  for (Polygon* p : {&outer, &inner, &line}) {
    for (Vec2& v : *p) v += shift;
  }
  centre += shift;
  const Vec2 extent = hi - lo + Vec2(2 * margin, 2 * margin);
  // The start: the middle of C's first side, heading against C's (counter-clockwise) order.
  const Vec2 start = (line[0] + line[1]) / 2;
  const Vec2 back = line[0] - line[1];
  double heading = std::atan2(back.y(), back.x()) * 180 / M_PI;
  auto r1 = [](double v) { return std::round(v * 10) / 10; };
  std::string text = "codi-world 1\n";
  text += Printf("# codi world --random --seed %llu: %s, corridor %.0f mm\n",
                 static_cast<unsigned long long>(seed), ArenaShapeName(arena.shape), w);
  text += Printf("size %.1f %.1f\n", std::ceil(extent.x()), std::ceil(extent.y()));
  for (const Polygon* p : {&outer, &inner}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Vec2 &u = (*p)[i], &v = (*p)[(i + 1) % p->size()];
      text += Printf("wall %.1f %.1f %.1f %.1f\n", r1(u.x()), r1(u.y()), r1(v.x()), r1(v.y()));
    }
  }
  text += Printf("start %.1f %.1f %.1f\n", r1(start.x()), r1(start.y()), r1(heading));
  text += Printf("centre %.1f %.1f\n", r1(centre.x()), r1(centre.y()));
  arena.text = text;
  arena.centre_line = line;
  return arena;
}

bool HasLoop(const World& world) {
  const double side = std::max(world.width(), world.height());
  const double cell = std::max(5.0, side / 2000);
  const int nx = static_cast<int>(std::ceil(world.width() / cell));
  const int ny = static_cast<int>(std::ceil(world.height() / cell));
  auto at = [&](int i, int j) { return Vec2((i + 0.5) * cell, (j + 0.5) * cell); };
  const Vec2& o = world.centre();
  const int si = static_cast<int>(world.start().p.x() / cell);
  const int sj = static_cast<int>(world.start().p.y() / cell);
  if (si < 0 || sj < 0 || si >= nx || sj >= ny) return false;
  // Breadth-first over free cells, each labelled with the times its path from the start crossed
  // the ray from the centre towards +x (counter-clockwise +1). Two labels for one cell: a loop.
  constexpr int kUnseen = 1 << 30;
  auto index = [nx](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  std::vector<int> label(index(0, ny), kUnseen);
  std::vector<signed char> free_cell(label.size(), -1);
  auto is_free = [&](int i, int j) {
    signed char& f = free_cell[index(i, j)];
    if (f < 0) f = world.Clearance(at(i, j)) > kBodyRadius ? 1 : 0;
    return f == 1;
  };
  if (!is_free(si, sj)) return false;
  // A loop counts only round a centre the robot cannot reach: inside an island, not in the
  // free space it drives in (where any small circle would wind round it). A centre in a free
  // cell needs the whole search to tell whether the robot reaches it; one in an island, none.
  const int ci = static_cast<int>(std::floor(o.x() / cell));
  const int cj = static_cast<int>(std::floor(o.y() / cell));
  const bool centre_free = ci >= 0 && cj >= 0 && ci < nx && cj < ny && is_free(ci, cj);
  bool loop = false;
  std::deque<std::pair<int, int>> queue{{si, sj}};
  label[index(si, sj)] = 0;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    const int here = label[index(i, j)];
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny || !is_free(a, b)) continue;
      int next = here;
      if (dj[k] != 0 && at(i, j).x() > o.x()) {
        const double y0 = at(i, std::min(j, b)).y(), y1 = at(i, std::max(j, b)).y();
        if (y0 < o.y() && o.y() <= y1) next += dj[k];
      }
      int& seen = label[index(a, b)];
      if (seen == kUnseen) {
        seen = next;
        queue.emplace_back(a, b);
      } else if (seen != next) {
        if (!centre_free) return true;
        loop = true;
      }
    }
  }
  return loop && centre_free && label[index(ci, cj)] == kUnseen;
}

}  // namespace codi::robot
