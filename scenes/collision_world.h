#pragma once
// Collision and distance queries of moving shapes against a static environment,
// over FCL (broadphase: a dynamic AABB tree; narrowphase: GJK, FCL's own
// "indep" solver; meshes as OBBRSS bounding-volume hierarchies).
//
// Threads: a built CollisionWorld is read-only and its queries may run
// concurrently from any number of threads. A Probe carries the moving shape's
// FCL object and is changed by every query, so each thread uses its own.

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scenes/shapes.h"

namespace eugene::scenes {

class CollisionWorld;

// A moving shape prepared once (a mesh's bounding-volume hierarchy is built
// here) and queried at many poses. Not safe for concurrent use.
class Probe {
 public:
  // kBadInput with validate()'s reason when the shape is unusable.
  static core::Result<Probe> make(const Shape& shape);

  Probe(Probe&&) noexcept;
  Probe& operator=(Probe&&) noexcept;
  ~Probe();

 private:
  struct Impl;
  friend class CollisionWorld;
  friend bool collide(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b);
  friend double distance(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b);

  explicit Probe(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct Clearance {
  // Smallest distance [m] between the shape and any environment body; 0 when
  // touching or penetrating; +infinity for an empty world. FCL's GJK distance,
  // accurate to its 1e-6 m tolerance; nearest points are not reported (they can
  // be wrong in FCL 0.7, fcl#127 and #275).
  double distance = std::numeric_limits<double>::infinity();
  std::string_view nearest_body;  // name of the body at that distance, empty for an empty world
};

class CollisionWorld {
 public:
  // Builds the broadphase over the environment once. kBadInput naming the body
  // when a shape is unusable, a pose not finite and rigid, or a name repeated.
  static core::Result<CollisionWorld> build(std::vector<Body> environment);

  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  ~CollisionWorld();

  // The name of an environment body the probe at `pose` [world] overlaps, or
  // nullopt. Poses must be finite. When several do, the one reported is fixed by the world (its tree
  // order), not by the order of the bodies. Names point into this world.
  std::optional<std::string_view> collides(Probe& probe, const core::Transform& pose) const;
  Clearance distance(Probe& probe, const core::Transform& pose) const;
  // True when the probe at `pose` is at least `margin` [m] from every body.
  bool clear_by(Probe& probe, const core::Transform& pose, double margin) const;

  // Shape conveniences: build a probe per call (cheap for primitives; a mesh's
  // hierarchy is rebuilt every time, so prepare a Probe for repeated queries).
  core::Result<std::optional<std::string_view>> collides(const Shape& shape,
                                                         const core::Transform& pose) const;
  core::Result<Clearance> distance(const Shape& shape, const core::Transform& pose) const;
  core::Result<bool> clear_by(const Shape& shape, const core::Transform& pose, double margin) const;

  std::size_t size() const;
  const Body& body(std::size_t index) const;  // index < size(), in the order given to build()

 private:
  struct Impl;
  explicit CollisionWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Two moving shapes against each other (actor against actor, object against
// actor), each at its own pose [world].
bool collide(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b);
// Distance [m] between them, 0 when touching or penetrating (as in Clearance).
double distance(Probe& a, const core::Transform& pose_a, Probe& b, const core::Transform& pose_b);

// Distance [m] between the segments a0–a1 and b0–b1 [m, any one frame]
// (FCL's closed form for capsule axes): two capsules on them overlap by
// their radii's sum less this.
double segment_distance(const core::Vec3& a0, const core::Vec3& a1, const core::Vec3& b0,
                        const core::Vec3& b1);

}  // namespace eugene::scenes
