#pragma once
// One actor's piece of a local path (DESIGN §4 "Steering methods"): the
// steering method of its kind behind one interface, so local paths, timing
// and collision checks do not know which it is. A walking human follows a
// forward-only cubic Bézier curve (planning/bezier_steering.h); a car-like
// base a Reeds–Shepp path (planning/reeds_shepp.h), which may reverse.

#include <optional>
#include <variant>

#include "planning/bezier_steering.h"
#include "planning/pose2.h"
#include "planning/reeds_shepp.h"

namespace eugene::planning {

enum class Steering {
  kForwardBezier,  // walking: forward only, curvature below the kind's bound
  kReedsShepp,     // car-like: forward and reverse, turning radius 1 / bound
};

class ActorCurve {
 public:
  explicit ActorCurve(BezierCurve curve);
  explicit ActorCurve(ReedsSheppPath path);

  double length() const;  // [m] travelled, reverse included
  // The pose after `s` [m] of travel (clamped to [0, length()]) [m, world floor], [rad].
  Pose2 at_length(double s) const;
  // [1/m] the heading's change per metre of travel there, positive to the left.
  double curvature_at_length(double s) const;
  // The Bézier curve of a walking actor, nullptr for other kinds.
  const BezierCurve* bezier() const { return std::get_if<BezierCurve>(&curve_); }

 private:
  std::variant<BezierCurve, ReedsSheppPath> curve_;
};

// The piece from `from` to `to` for a steering method, with curvature bound
// `kappa_max` [1/m] and the Bézier search's `bending_weight`; nullopt when
// there is none (no admissible Bézier curve, a configuration not finite).
std::optional<ActorCurve> steer_actor(Steering steering, const Pose2& from, const Pose2& to, double kappa_max,
                                      double bending_weight);

}  // namespace eugene::planning
