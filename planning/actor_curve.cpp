#include "planning/actor_curve.h"

#include <algorithm>
#include <cmath>

namespace eugene::planning {

ActorCurve::ActorCurve(BezierCurve curve) : curve_(std::move(curve)) {}
ActorCurve::ActorCurve(ReedsSheppPath path) : curve_(std::move(path)) {}

double ActorCurve::length() const {
  return std::visit([](const auto& c) { return c.length(); }, curve_);
}

Pose2 ActorCurve::at_length(double s) const {
  if (const auto* bezier = std::get_if<BezierCurve>(&curve_)) {
    const CurvePoint p = bezier->at_length(s);
    return Pose2{p.position.x(), p.position.y(), p.heading};
  }
  return std::get<ReedsSheppPath>(curve_).at(s);
}

double ActorCurve::curvature_at_length(double s) const {
  if (const auto* bezier = std::get_if<BezierCurve>(&curve_)) return bezier->at_length(s).curvature;
  const ReedsSheppPath& path = std::get<ReedsSheppPath>(curve_);
  s = std::clamp(s, 0.0, path.length());
  for (int i = 0; i < path.segment_count; ++i) {
    const ReedsSheppSegment& segment = path.segments[i];
    const double extent = std::abs(segment.length);
    if (s <= extent || i == path.segment_count - 1) {
      if (segment.type == SteerType::kStraight) return 0.0;
      const double turn = segment.type == SteerType::kLeft ? 1.0 : -1.0;
      const double gear = segment.length < 0.0 ? -1.0 : 1.0;
      return turn * gear / path.turning_radius;
    }
    s -= extent;
  }
  return 0.0;
}

std::optional<ActorCurve> steer_actor(Steering steering, const Pose2& from, const Pose2& to, double kappa_max,
                                      double bending_weight) {
  if (steering == Steering::kReedsShepp) {
    auto path = reeds_shepp_shortest(from, to, 1.0 / kappa_max);
    if (!path) return std::nullopt;
    return ActorCurve(std::move(*path));
  }
  auto curve = steer_bezier(from, to, BezierSettings{kappa_max, bending_weight});
  if (!curve) return std::nullopt;
  return ActorCurve(std::move(*curve));
}

}  // namespace eugene::planning
