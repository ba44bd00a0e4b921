#pragma once
// The feasible region of the locomotion controller in the (v, ω) plane: the
// convex hull of the velocity-space points (thesis 4.3.2.2). The planner's time
// parameterization uses it to keep its (v, ω) profile inside what the motion
// library can play without extrapolation. Plain doubles, no CGAL.
//
// Coordinates are (v [m/s], ω [rad/s]). Containment and ranges do not depend
// on a metric; closest points do, and are measured in the scaled space
// (v, omega_scale · ω) of the VelocitySpace that built the hull.

#include <optional>
#include <vector>

#include "core/geometry.h"

namespace eugene::locomotion {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

struct HullPoint {
  core::Vec2 point = core::Vec2::Zero();  // (v [m/s], ω [rad/s]) on the hull or inside it
  double distance = 0.0;                  // [m/s] in the scaled metric, from the query to `point`
  int edge = -1;   // boundary edge vertices()[edge] → vertices()[edge + 1]; -1 when inside
  double t = 0.0;  // position along that edge, 0 at its start, 1 at its end
};

class VelocityHull {
 public:
  VelocityHull() = default;
  // `ccw` is a convex polygon in counter-clockwise order with at least three
  // vertices (v [m/s], ω [rad/s]); consecutive edges may be collinear where
  // cycles lie on a straight stretch of the boundary. omega_scale [m/s per rad/s].
  VelocityHull(std::vector<core::Vec2> ccw, double omega_scale);

  const std::vector<core::Vec2>& vertices() const { return vertices_; }
  double omega_scale() const { return omega_scale_; }

  // Inside or on the boundary, within `tolerance` [m/s, scaled metric].
  bool contains(double v, double omega, double tolerance = 1e-9) const;

  // The query itself when contained, else closest_boundary_point.
  HullPoint project(double v, double omega) const;
  // The closest point of the boundary in the scaled metric, whether the query
  // is inside or not. Ties go to the lowest edge index.
  HullPoint closest_boundary_point(double v, double omega) const;

  Interval speed_range() const;  // [m/s] smallest and largest v of the hull
  // Feasible ω [rad/s] at speed v [m/s]; nullopt when v is outside speed_range().
  std::optional<Interval> omega_range(double v) const;
  // The largest r [rad/s] with [-r, r] feasible at speed v: the symmetric turn
  // rate limit a planner can use without caring about the turn's direction.
  // nullopt when v is outside speed_range() or going straight (ω = 0) is not
  // feasible at v.
  std::optional<double> max_abs_omega(double v) const;
  // Feasible speeds [m/s] along a path of curvature kappa [1/m] (ω = kappa · v),
  // clipped to v ≥ 0; nullopt when no such speed is feasible.
  std::optional<Interval> speed_range_for_curvature(double kappa) const;

 private:
  // Parameter interval of the line p + s · d inside the polygon.
  std::optional<Interval> clip_line(const core::Vec2& p, const core::Vec2& d) const;

  std::vector<core::Vec2> vertices_;
  double omega_scale_ = 1.0;
};

}  // namespace eugene::locomotion
