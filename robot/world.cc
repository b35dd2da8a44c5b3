#include "robot/world.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "robot/khepera.h"

namespace codi::robot {

double SegmentDistance(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * d - p).norm();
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
  // The grid: per cell, the segments within reach of anywhere in the cell.
  nx_ = std::max(1, static_cast<int>(std::ceil(width_ / kCell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(height_ / kCell)));
  near_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  const double slack = kReach + kCell * std::sqrt(0.5);  // reach from anywhere in the cell
  for (int cy = 0; cy < ny_; ++cy) {
    for (int cx = 0; cx < nx_; ++cx) {
      const Vec2 mid((cx + 0.5) * kCell, (cy + 0.5) * kCell);
      auto& list = near_[static_cast<std::size_t>(cy * nx_ + cx)];
      for (std::size_t i = 0; i < segments_.size(); ++i) {
        if (SegmentDistance(mid, segments_[i]) <= slack) list.push_back(static_cast<int>(i));
      }
    }
  }
  all_.resize(segments_.size());
  for (std::size_t i = 0; i < all_.size(); ++i) all_[i] = static_cast<int>(i);
}

void World::AddSegment(const Vec2& a, const Vec2& b) { segments_.push_back({a, b}); }

const std::vector<int>& World::Near(const Vec2& p) const {
  const int cx = static_cast<int>(std::floor(p.x() / kCell));
  const int cy = static_cast<int>(std::floor(p.y() / kCell));
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return all_;
  return near_[static_cast<std::size_t>(cy * nx_ + cx)];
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
  for (int k = 0; k < 3; ++k) t[k] = max_t[k] + 1;
  for (int i : Near(o)) {
    const Segment& s = segments_[static_cast<std::size_t>(i)];
    // o + t u = a + q (b - a), with 2-D cross products; t = tn / den and q = qn / den are
    // tested without dividing.
    const Vec2 e = s.b - s.a, w = s.a - o;
    const double we = w.x() * e.y() - w.y() * e.x();
    for (int k = 0; k < 3; ++k) {
      double den = u[k].x() * e.y() - u[k].y() * e.x();
      double tn = we;
      double qn = w.x() * u[k].y() - w.y() * u[k].x();
      if (den < 0) {
        den = -den;
        tn = -tn;
        qn = -qn;
      }
      if (den > 0 && tn >= 0 && qn >= 0 && qn <= den && tn < t[k] * den) t[k] = tn / den;
    }
  }
}

namespace {

std::string Where(const std::string& name, int line) { return name + ":" + std::to_string(line); }

double Number(const std::string& tok, const std::string& name, int line, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (tok.empty() || end != tok.c_str() + tok.size() || errno != 0 || !std::isfinite(v)) {
    throw WorldError(Where(name, line) + ": expected a number for " + what + ", found '" + tok +
                     "'");
  }
  return v;
}

}  // namespace

World ParseWorld(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool header = false;
  bool have_size = false, have_start = false, have_centre = false;
  double width = 0, height = 0;
  std::vector<Segment> walls;
  std::vector<Box> boxes;
  Vec2 centre;
  int start_line = 0;
  Pose start;
  while (std::getline(in, raw)) {
    ++line;
    const std::size_t hash = raw.find('#');
    if (hash != std::string::npos) raw.resize(hash);
    std::istringstream words(raw);
    std::vector<std::string> tok;
    for (std::string w; words >> w;) tok.push_back(w);
    if (tok.empty()) continue;
    const std::string at = Where(name, line);
    if (!header) {
      if (tok.size() != 2 || tok[0] != "codi-world" || tok[1] != "1") {
        throw WorldError(at + ": expected the header 'codi-world 1'");
      }
      header = true;
      continue;
    }
    const std::string& key = tok[0];
    auto expect = [&](std::size_t n, const char* form) {
      if (tok.size() != n + 1) {
        throw WorldError(at + ": '" + key + "' takes " + std::to_string(n) + " numbers (" + form +
                         "), found " + std::to_string(tok.size() - 1));
      }
    };
    auto num = [&](std::size_t i, const char* what) { return Number(tok[i], name, line, what); };
    auto inside = [&](double x, double y) { return x >= 0 && y >= 0 && x <= width && y <= height; };
    if (key == "size") {
      expect(2, "size W H");
      if (have_size) throw WorldError(at + ": 'size' given twice");
      width = num(1, "W");
      height = num(2, "H");
      if (width < 100 || height < 100 || width > 100000 || height > 100000) {
        throw WorldError(at + ": the world must be 100..100000 mm on each side");
      }
      have_size = true;
      continue;
    }
    if (!have_size) throw WorldError(at + ": expected 'size W H' before '" + key + "'");
    if (key == "wall") {
      expect(4, "wall x1 y1 x2 y2");
      const Vec2 a(num(1, "x1"), num(2, "y1")), b(num(3, "x2"), num(4, "y2"));
      if (!inside(a.x(), a.y()) || !inside(b.x(), b.y())) {
        throw WorldError(at + ": the wall leaves the world [0,W]x[0,H]");
      }
      if ((a - b).norm() == 0) throw WorldError(at + ": the wall has zero length");
      walls.push_back({a, b});
    } else if (key == "box") {
      expect(4, "box x y w h");
      const Box b{num(1, "x"), num(2, "y"), num(3, "w"), num(4, "h")};
      if (b.w <= 0 || b.h <= 0) throw WorldError(at + ": the box needs w > 0 and h > 0");
      if (!inside(b.x, b.y) || !inside(b.x + b.w, b.y + b.h)) {
        throw WorldError(at + ": the box leaves the world [0,W]x[0,H]");
      }
      boxes.push_back(b);
    } else if (key == "start") {
      expect(3, "start x y heading_deg");
      if (have_start) throw WorldError(at + ": 'start' given twice");
      start.p = Vec2(num(1, "x"), num(2, "y"));
      start.heading = num(3, "heading_deg") * M_PI / 180;
      have_start = true;
      start_line = line;
    } else if (key == "centre") {
      expect(2, "centre x y");
      centre = Vec2(num(1, "x"), num(2, "y"));
      if (!inside(centre.x(), centre.y())) {
        throw WorldError(at + ": the centre is outside the world");
      }
      have_centre = true;
    } else {
      throw WorldError(at + ": unknown keyword '" + key +
                       "' (expected size, wall, box, start or centre)");
    }
  }
  if (!header) throw WorldError(Where(name, line) + ": expected the header 'codi-world 1'");
  if (!have_size) throw WorldError(Where(name, line) + ": missing 'size W H'");
  if (!have_start) throw WorldError(Where(name, line) + ": missing 'start x y heading_deg'");
  if (!have_centre) centre = Vec2(width / 2, height / 2);
  World world(width, height, std::move(walls), std::move(boxes), start, centre);
  if (world.Clearance(start.p) <= kBodyRadius) {
    throw WorldError(Where(name, start_line) +
                     ": the start pose puts the robot inside or against a wall or box");
  }
  return world;
}

World ReadWorldFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldError(path + ": cannot open for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return ParseWorld(s.str(), path);
}

}  // namespace codi::robot
