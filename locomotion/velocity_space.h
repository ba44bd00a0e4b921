#pragma once
// The velocity space of the locomotion controller (Pettré & Laumond 2006,
// thesis 4.3.2.2): one point (v, ω) per gait cycle, Delaunay-triangulated. A
// control input is located in a triangle and gets its three cycles with
// barycentric weights; inputs outside the convex hull are projected onto the
// hull boundary and the remaining speed difference goes into a bounded play
// rate. The triangulation (CGAL) stays inside velocity_space.cpp.
//
// Axis scaling. v and ω have different units, and both the Delaunay criterion
// and "closest hull point" need a metric. Both are computed in the scaled
// plane (v, omega_scale · ω). The default omega_scale = 1 m/s per rad/s makes
// 0.1 m/s of speed weigh like 0.1 rad/s (5.7 °/s) of turn rate. Human walking
// spans about 0–2 m/s and ±1.5 rad/s, so with the default both axes have
// similar extents: triangles of a regular grid of cycles stay well shaped
// (no slivers from one squashed axis), and a projection does not trade a big
// speed change for a tiny turn-rate change or the reverse. It also makes the
// perceptual costs comparable: at 1 m/s, an ω error of 0.1 rad/s bends the
// path by 0.1 m per metre walked, about as visible as a 10 % speed error.
//
// Determinism. Points are merged and inserted in a canonical order (by id,
// then by coordinates), so the triangulation, the hull and every query result
// depend only on the set of points, not on the order the caller gave them in;
// results are bit-identical for any permutation of the input.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "locomotion/velocity_hull.h"

namespace eugene::locomotion {

struct VelocityPoint {
  int id = 0;          // the caller's gait-cycle index; unique within a space
  double v = 0.0;      // [m/s] mean forward speed of the cycle
  double omega = 0.0;  // [rad/s] mean heading rate, positive turning left (+Z)
  std::string label;   // for plots and reports, e.g. "walk_02#3 (mirrored)"
};

struct VelocitySpaceSettings {
  double omega_scale = 1.0;  // [m/s per rad/s] see the header comment
  // Points closer than this [m/s, scaled metric] are one cycle: the one with
  // the lowest id is kept, the others are reported in merged().
  double merge_tolerance = 1e-3;
  // The set is refused when its convex hull is narrower than this [m/s, scaled
  // metric] in every direction: its triangles would be slivers whose weights
  // amplify measurement noise (cycle velocities are good to about 1 cm/s).
  double min_hull_width = 0.01;
  // Bounds of the play rate that covers the speed left after projection.
  double min_play_rate = 0.75;
  double max_play_rate = 1.25;
};

struct MergedPoint {
  int kept_id = 0;    // the cycle that stands for both
  int merged_id = 0;  // the cycle dropped as its duplicate
};

enum class Location {
  kFace,    // strictly inside a triangle: three non-zero weights
  kEdge,    // on an edge: two non-zero weights, the third vertex weighs 0
  kVertex,  // on a cycle's point: one weight 1, the others 0
};

struct VelocityQuery {
  // The triangle's three cycles (ids ascending) and their weights: each ≥ 0,
  // sum 1, and Σ weight · point = `blended`.
  std::array<int, 3> ids{};
  std::array<double, 3> weights{};
  Location location = Location::kFace;
  bool inside = true;                       // the query was inside the hull (blended = query)
  core::Vec2 blended = core::Vec2::Zero();  // (v [m/s], ω [rad/s]) the point the weights reproduce
  double distance = 0.0;                    // [m/s, scaled metric] query to blended; 0 when inside
  // Rate to play the blended cycle at [1 = recorded speed]. Playing faster
  // scales both v and ω, so the delivered velocity is play_rate · blended.
  // Inside the hull it is 1. Outside it is v_query / v_blended when that lies
  // within the settings' bounds. Otherwise the rate is clamped to the nearer
  // bound (1 when v_blended ≤ 0: a standing cycle cannot be sped up into
  // walking), play_rate_clamped is true unless the speeds already match, and
  // speed_residual says how much speed is left uncovered.
  double play_rate = 1.0;
  bool play_rate_clamped = false;
  double speed_residual = 0.0;  // [m/s] v_query - play_rate · v_blended
};

class VelocitySpace {
 public:
  // kBadInput when a value is not finite, an id repeats, fewer than three
  // distinct points remain after merging, or the points are (nearly) collinear.
  static core::Result<VelocitySpace> build(std::vector<VelocityPoint> points,
                                           const VelocitySpaceSettings& settings = {});

  // v [m/s], ω [rad/s]; kBadInput when either is not finite.
  core::Result<VelocityQuery> query(double v, double omega) const;

  const std::vector<VelocityPoint>& points() const;  // the kept points, ids ascending
  const std::vector<MergedPoint>& merged() const;    // by merged_id ascending
  // Delaunay edges as id pairs (first < second), sorted; for plots and checks.
  const std::vector<std::array<int, 2>>& edges() const;
  // Delaunay triangles as ids ascending, sorted.
  const std::vector<std::array<int, 3>>& triangles() const;
  const VelocityHull& hull() const;
  const VelocitySpaceSettings& settings() const;

 private:
  struct Impl;
  explicit VelocitySpace(std::shared_ptr<const Impl> impl);
  // Immutable after build, so copies share it; queries are const and safe to
  // run from several threads.
  std::shared_ptr<const Impl> impl_;
};

}  // namespace eugene::locomotion
