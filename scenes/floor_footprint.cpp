#include "scenes/floor_footprint.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace eugene::scenes {
namespace {

using core::Vec2;
using core::Vec3;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Counter-clockwise convex hull without collinear points (Andrew's monotone
// chain); two points for a segment, one for a point.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

// The part of a planar convex polygon [world] with z_lo <= z <= z_hi
// (Sutherland–Hodgman against the two planes).
std::vector<Vec3> clip_to_slab(std::vector<Vec3> polygon, double z_lo, double z_hi) {
  for (const auto& [z, keep_above] : {std::pair{z_lo, true}, std::pair{z_hi, false}}) {
    std::vector<Vec3> out;
    const auto inside = [&](const Vec3& p) { return keep_above ? p.z() >= z : p.z() <= z; };
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec3& a = polygon[i];
      const Vec3& b = polygon[(i + 1) % polygon.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(a + (b - a) * ((z - a.z()) / (b.z() - a.z())));
    }
    polygon = std::move(out);
    if (polygon.empty()) break;
  }
  return polygon;
}

std::vector<Vec2> projected(const std::vector<Vec3>& points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.emplace_back(p.x(), p.y());
  return out;
}

// A solid box's slice: its corners within the slab and its edges' crossings
// of the two planes, projected.
std::vector<Vec2> box_slice(const Box& box, const core::Transform& pose, double z_lo, double z_hi) {
  std::array<Vec3, 8> corner;
  for (int i = 0; i < 8; ++i) {
    const Vec3& h = box.half_extents;
    corner[i] = pose * Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  }
  std::vector<Vec2> points;
  for (const Vec3& c : corner)
    if (c.z() >= z_lo && c.z() <= z_hi) points.emplace_back(c.x(), c.y());
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;  // each edge once, from its lower-index corner
      const Vec3 &a = corner[i], &b = corner[i | bit];
      for (double z : {z_lo, z_hi}) {
        if ((a.z() - z) * (b.z() - z) < 0) {
          const Vec3 p = a + (b - a) * ((z - a.z()) / (b.z() - a.z()));
          points.emplace_back(p.x(), p.y());
        }
      }
    }
  }
  return points;
}

double segment_distance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

}  // namespace

FloorFootprint FloorFootprint::build(const std::vector<Body>& bodies, double z_lo, double z_hi) {
  FloorFootprint footprint;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    if (const auto* box = std::get_if<Box>(&body.shape)) {
      footprint.add_polygon(b, convex_hull(box_slice(*box, body.pose, z_lo, z_hi)));
    } else if (const auto* mesh = std::get_if<TriangleMesh>(&body.shape)) {
      for (const auto& t : mesh->triangles) {
        const std::vector<Vec3> slice =
            clip_to_slab({body.pose * mesh->vertices[t[0]], body.pose * mesh->vertices[t[1]],
                          body.pose * mesh->vertices[t[2]]},
                         z_lo, z_hi);
        footprint.add_polygon(b, convex_hull(projected(slice)));
      }
    } else {
      footprint.not_sliced_.push_back(b);
    }
  }
  footprint.index();
  return footprint;
}

void FloorFootprint::add_polygon(std::size_t body, const std::vector<Vec2>& points) {
  if (points.empty()) return;
  Box2 box{points.front(), points.front()};
  for (const Vec2& p : points) box.lo = box.lo.cwiseMin(p), box.hi = box.hi.cwiseMax(p);
  points_.insert(points_.end(), points.begin(), points.end());
  first_.push_back(points_.size());
  body_.push_back(body);
  box_.push_back(box);
}

void FloorFootprint::index() {
  if (box_.empty()) return;
  Vec2 lo = box_.front().lo, hi = box_.front().hi;
  for (const Box2& b : box_) lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi);
  // 10 cm cells, coarser for very large scenes so that the grid stays small.
  constexpr int kMaxCellsPerSide = 1024;
  cell_ = std::max(0.1, (hi - lo).maxCoeff() / kMaxCellsPerSide);
  origin_ = lo;
  columns_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
  rows_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
  cells_.assign(static_cast<std::size_t>(columns_) * rows_, {});
  for (std::size_t i = 0; i < box_.size(); ++i) {
    const int i0 = static_cast<int>((box_[i].lo.x() - lo.x()) / cell_);
    const int i1 = static_cast<int>((box_[i].hi.x() - lo.x()) / cell_);
    const int j0 = static_cast<int>((box_[i].lo.y() - lo.y()) / cell_);
    const int j1 = static_cast<int>((box_[i].hi.y() - lo.y()) / cell_);
    for (int j = j0; j <= j1; ++j)
      for (int c = i0; c <= i1; ++c) cells_[static_cast<std::size_t>(j) * columns_ + c].push_back(i);
  }
}

std::optional<std::size_t> FloorFootprint::disc_hits(const Vec2& centre, double radius) const {
  if (cells_.empty()) return std::nullopt;
  // Clamped before the cast, so that far-away (or non-finite) coordinates
  // stay defined.
  const auto index = [&](double at, double origin, int count) {
    const double cell = std::floor((at - origin) / cell_);
    return static_cast<int>(std::clamp(std::isnan(cell) ? 0.0 : cell, 0.0, static_cast<double>(count - 1)));
  };
  const auto column = [&](double x) { return index(x, origin_.x(), columns_); };
  const auto row = [&](double y) { return index(y, origin_.y(), rows_); };
  const double r2 = radius * radius;
  for (int j = row(centre.y() - radius); j <= row(centre.y() + radius); ++j) {
    for (int c = column(centre.x() - radius); c <= column(centre.x() + radius); ++c) {
      for (std::size_t i : cells_[static_cast<std::size_t>(j) * columns_ + c]) {
        const Box2& box = box_[i];
        if (centre.x() + radius < box.lo.x() || centre.x() - radius > box.hi.x() ||
            centre.y() + radius < box.lo.y() || centre.y() - radius > box.hi.y()) {
          continue;
        }
        const Vec2* p = points_.data() + first_[i];
        const std::size_t n = first_[i + 1] - first_[i];
        bool inside = n >= 3;
        for (std::size_t k = 0; k < n; ++k) {
          const Vec2& a = p[k];
          const Vec2& b = p[(k + 1) % n];
          if (segment_distance2(centre, a, b) < r2) return body_[i];
          inside = inside && cross(a, b, centre) > 0;
        }
        if (inside) return body_[i];
      }
    }
  }
  return std::nullopt;
}

}  // namespace eugene::scenes
