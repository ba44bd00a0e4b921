#pragma once
// Local paths of the reduced model (thesis 4.3.3.1): each actor follows the
// piece of its steering method (planning/actor_curve.h: a forward-only cubic
// Bézier curve for a walker), the object a
// straight line in its configuration space (position lerp, rotation slerp —
// a yaw-only rotation stays yaw-only), all driven by one normalised parameter
// s ∈ [0, 1] (actors at the same fraction of their curve's length). A local
// path from a to b is a different motion from b to a, so edges are directed.
//
// The object's straight line is taken in its carriers' floor frame when it
// has carriers (their mean position and mean heading): its pose relative to
// that frame is interpolated and carried along as they walk. A world-frame
// line would cut the corner of every turn while the carriers walk its arc,
// leaving their reach on any turn longer than a step; relative to them the
// object stays where their hands are.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planning/actor_curve.h"
#include "planning/reduced_model.h"

namespace eugene::planning {

struct PathSettings {
  double kappa_max = 2.0;        // [1/m] sharpest walking turn: radius 0.5 m
  double bending_weight = 1.0;   // of the Bézier search (bezier_steering.h)
  double resolution = 0.02;      // [m] check step; object rotation counts as object_radius · angle
  double object_weight = 0.5;    // [1] weight of the object's motion [m] in a path's cost
  double max_edge_length = 6.0;  // [m] no local path is tried between configurations farther apart
  // [rad] largest angle between an actor's heading, at either end, and the
  // chord to the other end: walking humans do not loop around to reach a
  // point behind them, and the test is far cheaper than the Bézier search.
  double max_end_angle = 1.4;
  // Actors whose mean floor frame the object's straight line is taken in;
  // empty for the world frame (no carrier).
  std::vector<int> object_carriers;
  // Each actor's steering method, in scene order; actors beyond the list
  // walk (forward Bézier). The end-angle test applies to walkers only.
  std::vector<Steering> steering;
  Steering steering_of(int actor) const;
  std::string validate() const;  // empty when usable
};

class LocalPath {
 public:
  // nullopt when an actor has no admissible curve (bezier_steering.h) or
  // would have to turn more than max_end_angle (or turn on the spot).
  static std::optional<LocalPath> steer(const Configuration& from, const Configuration& to,
                                        const PathSettings& settings, double object_radius);

  const Configuration& from() const { return from_; }
  const Configuration& to() const { return to_; }
  const std::vector<ActorCurve>& curves() const { return curves_; }  // per actor

  // The configuration at s ∈ [0, 1] (clamped); exact at both ends.
  Configuration at(double s) const;
  // [m] Σ actor curve lengths + object_weight · (translation + object_radius · angle).
  double cost() const { return cost_; }
  // [m] the largest distance any entity travels (actor curve, object motion).
  double extent() const { return extent_; }
  // Samples needed so that consecutive ones are at most `resolution` apart.
  int steps(double resolution) const;

 private:
  Configuration from_, to_;
  std::vector<ActorCurve> curves_;
  std::vector<int> carriers_;
  // With carriers: the object's pose in their floor frame at from and at to.
  std::array<core::Vec3, 2> object_in_carriers_{};
  std::array<core::Quat, 2> rotation_in_carriers_{core::Quat::Identity(), core::Quat::Identity()};
  double object_radius_ = 0.0;
  double cost_ = 0.0, extent_ = 0.0;
};

// [m] a lower bound of any local path's cost between a and b (chords instead
// of curves): the A* heuristic and the nearest-first order.
double cost_lower_bound(const Configuration& a, const Configuration& b, const PathSettings& settings,
                        double object_radius);
// [m] the largest distance an actor's base moves between a and b, on the floor.
double largest_chord(const Configuration& a, const Configuration& b);

// True when every interior sample (spaced by `resolution`) keeps the link and
// is free of collision (with the model's margin); the ends are taken as
// checked. Samples are visited in bisection order, the link (cheap) before
// the collision check, so a blocked path is usually found after a few.
bool path_valid(ModelData& data, const LocalPath& path, double resolution);

}  // namespace eugene::planning
