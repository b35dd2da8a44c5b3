#include "robot/world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "common/files.h"
#include "common/tokenizer.h"

namespace codi::robot {

double SegmentDistanceSquared(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * d - p).squaredNorm();
}

double SegmentDistance(const Vec2& p, const Segment& s) {
  return std::sqrt(SegmentDistanceSquared(p, s));
}

World::World(double width, double height, std::vector<Segment> walls, std::vector<Box> boxes,
             const Pose& start, const Vec2& centre)
    : width_(width),
      height_(height),
      start_(start),
      centre_(centre),
      walls_(std::move(walls)),
      boxes_(std::move(boxes)) {
  AddSegment({0, 0}, {width, 0});
  AddSegment({width, 0}, {width, height});
  AddSegment({width, height}, {0, height});
  AddSegment({0, height}, {0, 0});
  for (const Segment& w : walls_) AddSegment(w.a, w.b);
  for (const Box& b : boxes_) {
    const Vec2 p0(b.x, b.y), p1(b.x + b.w, b.y), p2(b.x + b.w, b.y + b.h), p3(b.x, b.y + b.h);
    AddSegment(p0, p1);
    AddSegment(p1, p2);
    AddSegment(p2, p3);
    AddSegment(p3, p0);
  }
  // The grid: per cell, the segments within reach of anywhere in the cell. Each segment visits
  // only the cells of its bounding box grown by the reach, in segment order, so every list is
  // in index order and building costs the walls' length, not cells x segments.
  nx_ = std::max(1, static_cast<int>(std::ceil(width_ / kCell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height_ / kCell)));
  near_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  near_body_.assign(near_.size(), {});
  const double slack = kReach + kCell * std::sqrt(0.5);  // reach from anywhere in the cell
  const double body_slack = kBodyRadius + kCell * std::sqrt(0.5);
  auto cell_range = [&](double lo, double hi, int n) {
    const int a = std::max(0, static_cast<int>(std::floor((lo - slack) / kCell)) - 1);
    const int b = std::min(n - 1, static_cast<int>(std::floor((hi + slack) / kCell)) + 1);
    return std::make_pair(a, b);
  };
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& sg = segments_[i];
    const auto [x0, x1] =
        cell_range(std::min(sg.a.x(), sg.b.x()), std::max(sg.a.x(), sg.b.x()), nx_);
    const auto [y0, y1] =
        cell_range(std::min(sg.a.y(), sg.b.y()), std::max(sg.a.y(), sg.b.y()), ny_);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        const Vec2 mid((cx + 0.5) * kCell, (cy + 0.5) * kCell);
        const double d = SegmentDistance(mid, sg);
        const std::size_t cell = static_cast<std::size_t>(cy * nx_ + cx);
        if (d <= slack) near_[cell].push_back(static_cast<int>(i));
        if (d <= body_slack) near_body_[cell].push_back(static_cast<int>(i));
      }
    }
  }
  all_.resize(segments_.size());
  for (std::size_t i = 0; i < all_.size(); ++i) all_[i] = static_cast<int>(i);
}

void World::AddSegment(const Vec2& a, const Vec2& b) { segments_.push_back({a, b}); }

int World::CellOf(const Vec2& p) const {
  // Inside the grid the quotients are >= 0, where truncation is the floor; anything else (NaN
  // too) is outside.
  const double fx = p.x() / kCell, fy = p.y() / kCell;
  if (!(fx >= 0 && fx < nx_ && fy >= 0 && fy < ny_)) return -1;
  return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
}

const std::vector<int>& World::Near(const Vec2& p) const {
  const int cell = CellOf(p);
  return cell < 0 ? all_ : near_[static_cast<std::size_t>(cell)];
}

const std::vector<int>& World::NearBody(const Vec2& p) const {
  const int cell = CellOf(p);
  return cell < 0 ? all_ : near_body_[static_cast<std::size_t>(cell)];
}

double World::Clearance(const Vec2& p) const {
  if (p.x() < 0 || p.y() < 0 || p.x() > width_ || p.y() > height_) return -1;
  for (const Box& b : boxes_) {
    if (b.Contains(p)) return -1;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) best = std::min(best, SegmentDistance(p, s));
  return best;
}

void World::Cast3(const Vec2& o, const Vec2 u[3], const double max_t[3], double t[3]) const {
  const std::vector<int>& near = Near(o);
  for (int k = 0; k < 3; ++k) {
    t[k] = max_t[k] + 1;
    Cast1(near, o.x(), o.y(), u[k].x(), u[k].y(), &t[k]);
  }
}

// o + t u = a + q (b - a), with 2-D cross products; t = tn / den and q = qn / den are tested
// without dividing.
void World::Cast1(const std::vector<int>& near, double ox, double oy, double ux, double uy,
                  double* t) const {
  for (int i : near) {
    const Segment& s = segments_[static_cast<std::size_t>(i)];
    const double ex = s.b.x() - s.a.x(), ey = s.b.y() - s.a.y();
    const double wx = s.a.x() - ox, wy = s.a.y() - oy;
    double den = ux * ey - uy * ex;
    double tn = wx * ey - wy * ex;
    double qn = wx * uy - wy * ux;
    if (den < 0) {
      den = -den;
      tn = -tn;
      qn = -qn;
    }
    if (den > 0 && tn >= 0 && qn >= 0 && qn <= den && tn < *t * den) *t = tn / den;
  }
}

namespace {

// W rays side by side (GCC and Clang vector extensions: SSE2 registers for W = 2, AVX2 for
// W = 4), each with Cast1's arithmetic. A comparison gives a lane mask of all ones or zeros.
// The rays go in groups of W, the last group overlapping the one before when n is not a
// multiple of W (a ray's result does not depend on how often it is cast); n >= W.
template <int W>
struct Lanes;
template <>
struct Lanes<2> {
  using V = double __attribute__((vector_size(16)));
  using Vi = std::int64_t __attribute__((vector_size(16)));
};
template <>
struct Lanes<4> {
  using V = double __attribute__((vector_size(32)));
  using Vi = std::int64_t __attribute__((vector_size(32)));
};

template <int W>
inline __attribute__((always_inline)) void CastGroups(const std::vector<Segment>& segments,
                                                      const std::vector<int>& near, int n,
                                                      const double* ox, const double* oy,
                                                      const double* ux, const double* uy,
                                                      double* t) {
  // The vector types come from specializations: GCC 12 drops a vector_size that depends on a
  // template parameter.
  using V = typename Lanes<W>::V;
  using Vi = typename Lanes<W>::Vi;
  static_assert(sizeof(V) == 8 * W && sizeof(Vi) == 8 * W);
  const Vi sign_bit = Vi{} + std::numeric_limits<std::int64_t>::min();
  for (int k0 = 0; k0 < n; k0 += W) {
    const int k = std::min(k0, n - W);
    V vox, voy, vux, vuy, vt;
    std::memcpy(&vox, ox + k, sizeof vox);
    std::memcpy(&voy, oy + k, sizeof voy);
    std::memcpy(&vux, ux + k, sizeof vux);
    std::memcpy(&vuy, uy + k, sizeof vuy);
    std::memcpy(&vt, t + k, sizeof vt);
    for (int i : near) {
      const Segment& s = segments[static_cast<std::size_t>(i)];
      const double ex = s.b.x() - s.a.x(), ey = s.b.y() - s.a.y();
      const V wx = s.a.x() - vox, wy = s.a.y() - voy;
      const V den0 = vux * ey - vuy * ex;
      // Cast1's change of sign when den < 0, on the sign bit (exact); den = -0 or NaN makes
      // no hit either way.
      const Vi flip = __builtin_bit_cast(Vi, den0) & sign_bit;
      const V den = __builtin_bit_cast(V, __builtin_bit_cast(Vi, den0) ^ flip);
      const V tn = __builtin_bit_cast(V, __builtin_bit_cast(Vi, wx * ey - wy * ex) ^ flip);
      const V qn = __builtin_bit_cast(V, __builtin_bit_cast(Vi, wx * vuy - wy * vux) ^ flip);
      const V q = tn / den;
      const Vi hit = (den > 0) & (tn >= 0) & (qn >= 0) & (qn <= den) & (tn < vt * den);
      vt = __builtin_bit_cast(
          V, (hit & __builtin_bit_cast(Vi, q)) | (~hit & __builtin_bit_cast(Vi, vt)));
    }
    std::memcpy(t + k, &vt, sizeof vt);
  }
}

void CastGroups2(const std::vector<Segment>& segments, const std::vector<int>& near, int n,
                 const double* ox, const double* oy, const double* ux, const double* uy,
                 double* t) {
  CastGroups<2>(segments, near, n, ox, oy, ux, uy, t);
}

#if defined(__x86_64__)
// AVX2 without FMA: the products are rounded before they are subtracted, as everywhere else.
__attribute__((target("avx2"))) void CastGroups4(const std::vector<Segment>& segments,
                                                 const std::vector<int>& near, int n,
                                                 const double* ox, const double* oy,
                                                 const double* ux, const double* uy, double* t) {
  CastGroups<4>(segments, near, n, ox, oy, ux, uy, t);
}
const bool kHaveAvx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
#endif

}  // namespace

void World::CastRays(const Vec2& p, int n, const double* ox, const double* oy, const double* ux,
                     const double* uy, double* t) const {
  const std::vector<int>& near = Near(p);
  if (near.empty()) return;
#if defined(__x86_64__)
  if (kHaveAvx2 && n >= 4) return CastGroups4(segments_, near, n, ox, oy, ux, uy, t);
#endif
  if (n >= 2) return CastGroups2(segments_, near, n, ox, oy, ux, uy, t);
  for (int k = 0; k < n; ++k) Cast1(near, ox[k], oy[k], ux[k], uy[k], &t[k]);
}

World ParseWorld(const std::string& text, const std::string& name) {
  const Tokenizer tz(text, name);
  const std::vector<Line>& lines = tz.lines();
  if (lines.empty() || lines[0].tokens.size() != 2 || lines[0].tokens[0].text != "codi-world" ||
      lines[0].tokens[1].text != "1") {
    tz.Fail(lines.empty() ? tz.last_line() : lines[0].number, "expected the header 'codi-world 1'");
  }
  bool have_size = false, have_start = false, have_centre = false;
  double width = 0, height = 0;
  std::vector<Segment> walls;
  std::vector<Box> boxes;
  Vec2 centre;
  int start_line = 0;
  Pose start;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<Token>& tok = lines[k].tokens;
    const int line = lines[k].number;
    const std::string& key = tok[0].text;
    auto expect = [&](std::size_t n, const char* form) {
      if (tok.size() != n + 1) {
        tz.Fail(line, "'" + key + "' takes " + std::to_string(n) + " numbers (" + form +
                          "), found " + std::to_string(tok.size() - 1));
      }
    };
    // A coordinate inside the world (lo..hi), or any number in lo..hi.
    auto num = [&](std::size_t i, const char* what, double lo, double hi) {
      return tz.Real(tok[i], lo, hi, std::string("a number for ") + what);
    };
    auto inside = [&](double x, double y) { return x >= 0 && y >= 0 && x <= width && y <= height; };
    auto once = [&](bool* seen) {
      if (*seen) tz.Fail(line, "'" + key + "' given twice");
      *seen = true;
    };
    if (tok[0].quoted) tz.Fail(line, "expected a keyword, found a quoted token");
    if (key == "size") {
      expect(2, "size W H");
      once(&have_size);
      width = num(1, "W", -1e9, 1e9);
      height = num(2, "H", -1e9, 1e9);
      if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide) {
        tz.Fail(line, "the world must be " + FormatReal(kMinSide) + ".." + FormatReal(kMaxSide) +
                          " mm on each side");
      }
      continue;
    }
    if (!have_size) tz.Fail(line, "expected 'size W H' before '" + key + "'");
    const double m = 2 * kMaxSide;  // any coordinate a message can still name
    if (key == "wall" || key == "box") {
      if (static_cast<int>(walls.size() + boxes.size()) == kMaxWalls) {
        tz.Fail(line, "expected at most " + std::to_string(kMaxWalls) + " walls and boxes");
      }
    }
    if (key == "wall") {
      expect(4, "wall x1 y1 x2 y2");
      const Vec2 a(num(1, "x1", -m, m), num(2, "y1", -m, m));
      const Vec2 b(num(3, "x2", -m, m), num(4, "y2", -m, m));
      if (!inside(a.x(), a.y()) || !inside(b.x(), b.y())) {
        tz.Fail(line, "the wall leaves the world [0,W]x[0,H]");
      }
      if ((a - b).norm() == 0) tz.Fail(line, "the wall has zero length");
      walls.push_back({a, b});
    } else if (key == "box") {
      expect(4, "box x y w h");
      const Box b{num(1, "x", -m, m), num(2, "y", -m, m), num(3, "w", -m, m), num(4, "h", -m, m)};
      if (b.w <= 0 || b.h <= 0) tz.Fail(line, "the box needs w > 0 and h > 0");
      if (!inside(b.x, b.y) || !inside(b.x + b.w, b.y + b.h)) {
        tz.Fail(line, "the box leaves the world [0,W]x[0,H]");
      }
      boxes.push_back(b);
    } else if (key == "start") {
      expect(3, "start x y heading_deg");
      once(&have_start);
      start.p = Vec2(num(1, "x", -m, m), num(2, "y", -m, m));
      start.heading = num(3, "heading_deg", -360, 360) * M_PI / 180;
      start_line = line;
    } else if (key == "centre") {
      expect(2, "centre x y");
      once(&have_centre);
      centre = Vec2(num(1, "x", -m, m), num(2, "y", -m, m));
      if (!inside(centre.x(), centre.y())) tz.Fail(line, "the centre is outside the world");
    } else {
      tz.Fail(line, "unknown keyword '" + key.substr(0, 40) +
                        "' (expected size, wall, box, start or centre)");
    }
  }
  if (!have_size) tz.Fail(tz.last_line(), "missing 'size W H'");
  if (!have_start) tz.Fail(tz.last_line(), "missing 'start x y heading_deg'");
  if (!have_centre) centre = Vec2(width / 2, height / 2);
  World world(width, height, std::move(walls), std::move(boxes), start, centre);
  if (world.Clearance(start.p) <= kBodyRadius) {
    tz.Fail(start_line, "the start pose puts the robot inside or against a wall or box");
  }
  return world;
}

World ReadWorldFile(const std::string& path) { return ParseWorld(ReadTextFile(path), path); }

}  // namespace codi::robot
