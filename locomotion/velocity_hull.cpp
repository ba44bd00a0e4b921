#include "locomotion/velocity_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace eugene::locomotion {
namespace {

double cross(const core::Vec2& a, const core::Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

VelocityHull::VelocityHull(std::vector<core::Vec2> ccw, double omega_scale)
    : vertices_(std::move(ccw)), omega_scale_(omega_scale) {}

bool VelocityHull::contains(double v, double omega, double tolerance) const {
  if (vertices_.size() < 3) return false;
  const core::Vec2 scale(1.0, omega_scale_);
  const core::Vec2 q = core::Vec2(v, omega).cwiseProduct(scale);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const core::Vec2 a = vertices_[i].cwiseProduct(scale);
    const core::Vec2 b = vertices_[(i + 1) % vertices_.size()].cwiseProduct(scale);
    const core::Vec2 e = b - a;
    // Signed distance of q from the edge's line, positive inside (left of a ccw edge).
    if (cross(e, q - a) < -tolerance * e.norm()) return false;
  }
  return true;
}

HullPoint VelocityHull::project(double v, double omega) const {
  if (contains(v, omega, 0.0)) return HullPoint{core::Vec2(v, omega), 0.0, -1, 0.0};
  return closest_boundary_point(v, omega);
}

HullPoint VelocityHull::closest_boundary_point(double v, double omega) const {
  const core::Vec2 scale(1.0, omega_scale_);
  const core::Vec2 q = core::Vec2(v, omega).cwiseProduct(scale);
  HullPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const core::Vec2& a = vertices_[i];
    const core::Vec2& b = vertices_[(i + 1) % vertices_.size()];
    const core::Vec2 as = a.cwiseProduct(scale);
    const core::Vec2 e = b.cwiseProduct(scale) - as;
    const double length2 = e.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((q - as).dot(e) / length2, 0.0, 1.0) : 0.0;
    const double distance = (as + t * e - q).norm();
    if (distance < best.distance) best = HullPoint{a + t * (b - a), distance, static_cast<int>(i), t};
  }
  return best;
}

Interval VelocityHull::speed_range() const {
  Interval range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const core::Vec2& p : vertices_) {
    range.lo = std::min(range.lo, p.x());
    range.hi = std::max(range.hi, p.x());
  }
  return range;
}

std::optional<Interval> VelocityHull::omega_range(double v) const {
  const Interval speeds = speed_range();
  if (!(v >= speeds.lo && v <= speeds.hi)) return std::nullopt;
  return clip_line(core::Vec2(v, 0.0), core::Vec2(0.0, 1.0));
}

std::optional<double> VelocityHull::max_abs_omega(double v) const {
  const std::optional<Interval> range = omega_range(v);
  if (!range || range->lo > 0.0 || range->hi < 0.0) return std::nullopt;
  return std::min(-range->lo, range->hi);
}

std::optional<Interval> VelocityHull::speed_range_for_curvature(double kappa) const {
  std::optional<Interval> range = clip_line(core::Vec2::Zero(), core::Vec2(1.0, kappa));
  if (!range || range->hi < 0.0) return std::nullopt;
  range->lo = std::max(range->lo, 0.0);
  return range;
}

std::optional<Interval> VelocityHull::clip_line(const core::Vec2& p, const core::Vec2& d) const {
  if (vertices_.size() < 3) return std::nullopt;
  Interval range{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const core::Vec2& a = vertices_[i];
    const core::Vec2 e = vertices_[(i + 1) % vertices_.size()] - a;
    // Inside means cross(e, p + s·d - a) >= 0, i.e. num + s·den >= 0.
    const double num = cross(e, p - a);
    const double den = cross(e, d);
    if (den > 0.0) {
      range.lo = std::max(range.lo, -num / den);
    } else if (den < 0.0) {
      range.hi = std::min(range.hi, -num / den);
    } else if (num < 0.0) {
      return std::nullopt;
    }
  }
  // A line through a single vertex can come out inverted by a rounding error;
  // that is a touching point, not an empty intersection.
  const double slack = 1e-12 * (1.0 + std::abs(range.lo) + std::abs(range.hi));
  if (range.lo > range.hi + slack) return std::nullopt;
  if (range.lo > range.hi) range.lo = range.hi = 0.5 * (range.lo + range.hi);
  return range;
}

}  // namespace eugene::locomotion
