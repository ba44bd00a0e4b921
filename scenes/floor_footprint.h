#pragma once
// The environment as seen by a vertical cylinder standing on the floor (a
// walking actor's reduced model): a point is inside the cylinder exactly when
// its height is within the cylinder's and its floor projection within the
// disc, so the cylinder meets a body exactly when the body's slice between
// those heights, projected onto the floor, meets the disc. Slices of
// triangle meshes (surfaces, as FCL checks them) and of boxes (solids) are
// convex polygons, kept in a uniform floor grid; a disc test is then exact
// 2-D geometry on the few polygons near it instead of GJK on every triangle
// whose bounding volume it overlaps. Other shapes (cylinders, spheres,
// capsules) are not sliced: their bodies are listed for the caller to check
// by other means (CollisionWorld). The slab is closed: geometry exactly at
// its bottom or top height (a floor surface at z = 0) counts as met, where
// FCL's tolerance would decide.
//
// Read-only once built; queries may run concurrently.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "scenes/shapes.h"

namespace eugene::scenes {

class FloorFootprint {
 public:
  // The slices of `bodies` (world poses) between heights z_lo < z_hi [m, world].
  static FloorFootprint build(const std::vector<Body>& bodies, double z_lo, double z_hi);

  // Index into the bodies given to build() of one whose slice meets the disc
  // (centre [m, world floor], radius [m]), or nullopt. Which one, when
  // several do, is fixed by the footprint, not meaningful.
  std::optional<std::size_t> disc_hits(const core::Vec2& centre, double radius) const;

  // Indices of the bodies that were not sliced (not a mesh or a box).
  const std::vector<std::size_t>& not_sliced() const { return not_sliced_; }
  std::size_t polygon_count() const { return body_.size(); }

 private:
  struct Box2 {
    core::Vec2 lo, hi;
  };
  void add_polygon(std::size_t body, const std::vector<core::Vec2>& points);
  void index();

  // Polygon i has points [first_[i], first_[i + 1]), counter-clockwise, or
  // fewer than three points (a segment or a point: a slice seen edge-on).
  std::vector<core::Vec2> points_;
  std::vector<std::size_t> first_{0};
  std::vector<std::size_t> body_;
  std::vector<Box2> box_;
  std::vector<std::size_t> not_sliced_;
  // Uniform grid over the polygons' bounds: cell (i, j) lists the polygons
  // whose boxes overlap it.
  core::Vec2 origin_ = core::Vec2::Zero();
  double cell_ = 0.1;  // [m]
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace eugene::scenes
