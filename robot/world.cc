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

namespace {

// The parse of a world file, a line at a time (ParseWorld).
class WorldReader {
 public:
  WorldReader(const std::string& text, const std::string& name) : tz_(text, name) {}

  World Read() {
    const std::vector<Line>& lines = tz_.lines();
    if (lines.empty() || lines[0].tokens.size() != 2 || lines[0].tokens[0].text != "codi-world" ||
        lines[0].tokens[1].text != "1") {
      tz_.Fail(lines.empty() ? tz_.last_line() : lines[0].number,
               "expected the header 'codi-world 1'");
    }
    for (std::size_t k = 1; k < lines.size(); ++k) Entry(lines[k]);
    if (!have_size_) tz_.Fail(tz_.last_line(), "missing 'size W H'");
    if (!have_start_) tz_.Fail(tz_.last_line(), "missing 'start x y heading_deg'");
    if (!have_centre_) centre_ = Vec2(width_ / 2, height_ / 2);
    World world(width_, height_, std::move(walls_), std::move(boxes_), start_, centre_);
    if (world.Clearance(start_.p) <= kBodyRadius) {
      tz_.Fail(start_line_, "the start pose puts the robot inside or against a wall or box");
    }
    return world;
  }

 private:
  // One line after the header: size, wall, box, start or centre.
  void Entry(const Line& l) {
    tok_ = &l.tokens;
    line_ = l.number;
    key_ = (*tok_)[0].text;
    if ((*tok_)[0].quoted) tz_.Fail(line_, "expected a keyword, found a quoted token");
    if (key_ == "size") return Size();
    if (!have_size_) tz_.Fail(line_, "expected 'size W H' before '" + key_ + "'");
    if (key_ == "wall" || key_ == "box") {
      if (static_cast<int>(walls_.size() + boxes_.size()) == kMaxWalls) {
        tz_.Fail(line_, "expected at most " + std::to_string(kMaxWalls) + " walls and boxes");
      }
    }
    if (key_ == "wall") return Wall();
    if (key_ == "box") return AddBox();
    if (key_ == "start") return Start();
    if (key_ == "centre") return Centre();
    tz_.Fail(line_, "unknown keyword '" + key_.substr(0, 40) +
                        "' (expected size, wall, box, start or centre)");
  }

  void Size() {
    Expect(2, "size W H");
    Once(&have_size_);
    width_ = Num(1, "W", -1e9, 1e9);
    height_ = Num(2, "H", -1e9, 1e9);
    if (width_ < kMinSide || height_ < kMinSide || width_ > kMaxSide || height_ > kMaxSide) {
      tz_.Fail(line_, "the world must be " + FormatReal(kMinSide) + ".." + FormatReal(kMaxSide) +
                          " mm on each side");
    }
  }
  void Wall() {
    Expect(4, "wall x1 y1 x2 y2");
    const Vec2 a(Num(1, "x1"), Num(2, "y1"));
    const Vec2 b(Num(3, "x2"), Num(4, "y2"));
    if (!Inside(a.x(), a.y()) || !Inside(b.x(), b.y())) {
      tz_.Fail(line_, "the wall leaves the world [0,W]x[0,H]");
    }
    if ((a - b).norm() == 0) tz_.Fail(line_, "the wall has zero length");
    walls_.push_back({a, b});
  }
  void AddBox() {
    Expect(4, "box x y w h");
    const Box b{Num(1, "x"), Num(2, "y"), Num(3, "w"), Num(4, "h")};
    if (b.w <= 0 || b.h <= 0) tz_.Fail(line_, "the box needs w > 0 and h > 0");
    if (!Inside(b.x, b.y) || !Inside(b.x + b.w, b.y + b.h)) {
      tz_.Fail(line_, "the box leaves the world [0,W]x[0,H]");
    }
    boxes_.push_back(b);
  }
  void Start() {
    Expect(3, "start x y heading_deg");
    Once(&have_start_);
    start_.p = Vec2(Num(1, "x"), Num(2, "y"));
    start_.heading = Num(3, "heading_deg", -360, 360) * M_PI / 180;
    start_line_ = line_;
  }
  void Centre() {
    Expect(2, "centre x y");
    Once(&have_centre_);
    centre_ = Vec2(Num(1, "x"), Num(2, "y"));
    if (!Inside(centre_.x(), centre_.y())) tz_.Fail(line_, "the centre is outside the world");
  }

  void Expect(std::size_t n, const char* form) const {
    if (tok_->size() != n + 1) {
      tz_.Fail(line_, "'" + key_ + "' takes " + std::to_string(n) + " numbers (" + form +
                          "), found " + std::to_string(tok_->size() - 1));
    }
  }
  // Token i as a number in lo..hi (by default any coordinate a message can still name).
  double Num(std::size_t i, const char* what, double lo = -2 * kMaxSide,
             double hi = 2 * kMaxSide) const {
    return tz_.Real((*tok_)[i], lo, hi, std::string("a number for ") + what);
  }
  bool Inside(double x, double y) const { return x >= 0 && y >= 0 && x <= width_ && y <= height_; }
  void Once(bool* seen) const {
    if (*seen) tz_.Fail(line_, "'" + key_ + "' given twice");
    *seen = true;
  }

  const Tokenizer tz_;
  const std::vector<Token>* tok_ = nullptr;
  int line_ = 0;
  std::string key_;
  bool have_size_ = false, have_start_ = false, have_centre_ = false;
  double width_ = 0, height_ = 0;
  std::vector<Segment> walls_;
  std::vector<Box> boxes_;
  Vec2 centre_;
  int start_line_ = 0;
  Pose start_;
};

}  // namespace

World ParseWorld(const std::string& text, const std::string& name) {
  return WorldReader(text, name).Read();
}

World ReadWorldFile(const std::string& path) { return ParseWorld(ReadTextFile(path), path); }

}  // namespace codi::robot
