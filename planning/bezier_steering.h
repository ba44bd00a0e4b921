#pragma once
// Forward-only cubic Bézier local paths for a walking actor's reduced model
// (x, y, θ) (thesis 4.3.3.1; DESIGN §4 "Steering methods").
//
// The control points are P0 = start, P1 = P0 + d0 (cos θ0, sin θ0),
// P2 = P3 - d1 (cos θ1, sin θ1), P3 = goal with d0, d1 > 0, so the curve leaves
// the start along its heading and arrives along the goal's heading. The actor's
// heading along the curve is the tangent direction, so "forward only" means
// the tangent never vanishes (no cusp) — which a finite curvature bound
// implies. d0 and d1 are searched (a log-spaced grid refined by pattern
// search) to minimise length + bending_weight · ∫κ² ds / κ_max² among the
// curves whose |curvature| stays below κ_max (an exact polynomial test, see
// within_curvature_bound); when none does, there is no
// local path and steer_bezier says so with an empty optional.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "planning/pose2.h"

namespace eugene::planning {

struct BezierSettings {
  // [1/m] largest |curvature| the actor may walk; from the motion library's
  // (v, ω) hull as max |ω| / v.
  double kappa_max = 2.0;
  // [1] weight of the bending energy ∫κ² ds / κ_max² [m] against the length
  // [m]; 0 gives the shortest admissible curve, which hugs the bound.
  double bending_weight = 1.0;

  std::string validate() const;  // empty when usable
};

// A point of the curve.
struct CurvePoint {
  core::Vec2 position;     // [m, world]
  double heading = 0.0;    // [rad] tangent direction, from +X toward +Y, wrapped to (-pi, pi]
  double curvature = 0.0;  // [1/m] positive turning left
};

class BezierCurve {
 public:
  // Control points [m, world]. A curve whose four points coincide is a
  // zero-length stay at `heading` [rad].
  BezierCurve(const std::array<core::Vec2, 4>& control, double heading_at_rest = 0.0);

  const std::array<core::Vec2, 4>& control_points() const { return control_; }
  double length() const { return length_; }  // [m]

  CurvePoint at_parameter(double u) const;  // u in [0, 1], clamped
  CurvePoint at_length(double s) const;     // s [m] in [0, length()], clamped
  double parameter_at_length(double s) const;

  // Points from start to end (both included) at most `resolution` [m] apart
  // along the curve, for collision checking. resolution > 0.
  std::vector<CurvePoint> sample(double resolution) const;

  // Largest |curvature| [1/m] over the curve, located by dense sampling and
  // refined by golden-section search around the peaks.
  double max_abs_curvature() const;
  // Whether |curvature| < kappa_max [1/m] everywhere and the tangent never
  // reverses, decided on a polynomial (exact up to rounding) instead of by
  // sampling the curvature: the test the steering search applies to its
  // candidates. A straight cusp is found by a tangent scan at 16 samples,
  // which misses a curve that turns back twice within 1/16 of its parameter.
  bool within_curvature_bound(double kappa_max) const;

 private:
  std::array<core::Vec2, 4> control_;
  double heading_at_rest_;
  // Cumulative length at the ends of kPieces equal parameter intervals.
  std::vector<double> cumulative_;
  double length_ = 0.0;
};

// The local path from `from` to `to`, or nullopt when no admissible curve
// exists (or a configuration is not finite). `settings` must validate.
std::optional<BezierCurve> steer_bezier(const Pose2& from, const Pose2& to, const BezierSettings& settings);

}  // namespace eugene::planning
